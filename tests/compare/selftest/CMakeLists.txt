# The comparisons that tests/compare/selftest.sh checks, made by the suite's
# own rast_compare (../compare.cmake) in a project of their own, so that a
# renderer can be swapped for a script that draws the wrong picture or
# fails. selftest.sh configures it with:
#   RAST_SOURCE_DIR       the rast source tree
#   RAST, OSMESA          the two renderers
#   RAST_DIFF_EXECUTABLE  rast-diff (RastImageTest.cmake reads it)
#   WORK                  the selftest's folder: results in WORK/compare/<case>,
#                         moved-osmesa.sh and broken-rast.sh beside them
cmake_minimum_required(VERSION 3.25)
project(rast_compare_selftest NONE)
enable_testing()
include(${RAST_SOURCE_DIR}/cmake/RastImageTest.cmake)
include(${RAST_SOURCE_DIR}/tests/compare/compare.cmake)

set(data ${RAST_SOURCE_DIR}/tests/compare/data)
set(policy --tolerance 1 --radius 1 --shift-budget 0 --shift-window-max 0)

# case(name scene rast osmesa [NOTE text]): the test compare_<name>.
function(case name scene rast osmesa)
  rast_compare(NAME compare_${name} SCENE ${data}/${scene} OUT ${WORK}/compare/${name}
    RAST ${rast} OSMESA ${osmesa} ${ARGN} POLICY ${policy})
endfunction()

case(same selftest.scene ${RAST} ${OSMESA})
case(label selftest-label.scene ${RAST} ${OSMESA} NOTE "the label is masked")
case(circle selftest-circle.scene ${RAST} ${OSMESA})
case(moved selftest.scene ${RAST} ${WORK}/moved-osmesa.sh)
case(broken selftest.scene ${WORK}/broken-rast.sh ${OSMESA})
case(broken_reference selftest.scene ${RAST} ${WORK}/broken-osmesa.sh)
rast_compare(NAME compare_depth DEPTH SCENE ${data}/selftest.scene OUT ${WORK}/compare/depth
  RAST ${RAST} OSMESA ${OSMESA} POLICY ${policy})
