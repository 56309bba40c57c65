# The comparison tests (docs/validation.md): every scene of scenes/ drawn by
# rast and by rast-osmesa (OpenGL through OSMesa's llvmpipe), the two
# pictures judged by rast-diff under the project's policy below. Each
# comparison is a rast_add_image_test (cmake/RastImageTest.cmake) with
# rast-osmesa as its REFERENCE_COMMAND, made by rast_compare (compare.cmake).
#
#   compare_prepare   starts a run: a new run id in compare/run-id (fixture setup)
#   compare_<name>    scenes/<name>.scene: writes compare/<name>/rast.png,
#                     osmesa.png, diff.png and result.json
#   compare_embedded-default  the same for the built-in scene (no scene file)
#   compare_gallery   gallery/index.html from every compare/<name>/ (fixture
#                     cleanup: it runs after all compare tests, passed or failed)
#   compare_selftest  the comparison's and the gallery's own tests (selftest.sh)
#
# All are labelled `compare`: ctest -L compare. Running a single
# compare_<name> (ctest -R) brings the other two in with it.
if(NOT TARGET rast-osmesa OR NOT TARGET rast-diff)
  return()
endif()

# The policy, strictest the corpus allows; each number's reason is in
# docs/validation.md ("The policy"). Never loosen one without writing there why.
set(RAST_COMPARE_POLICY
  --tolerance 1
  --radius 1
  --edge-threshold 1
  --shift-budget 0
  --shift-window 8
  --shift-window-max 0
  --fail-empty)

# Per-scene exceptions: rast_compare_override(NAME REASON "why" OPTIONS ...)
# appends OPTIONS (the later value of an option wins) for compare_NAME, and
# prints REASON in its log. There are none; a scene that fails is fixed (the
# renderer or the scene), not excused. Any override must also be listed in
# docs/validation.md.
function(rast_compare_override name)
  cmake_parse_arguments(PARSE_ARGV 1 O "" "REASON" "OPTIONS")
  if(NOT O_REASON OR NOT O_OPTIONS)
    message(FATAL_ERROR "rast_compare_override(${name}): needs REASON and OPTIONS")
  endif()
  set(RAST_COMPARE_OVERRIDE_${name} ${O_OPTIONS} PARENT_SCOPE)
  set(RAST_COMPARE_OVERRIDE_REASON_${name} "${O_REASON}" PARENT_SCOPE)
endfunction()

set(CMP_DIR ${CMAKE_CURRENT_LIST_DIR})
set(CMP_OUT ${CMAKE_BINARY_DIR}/compare)
set(CMP_GALLERY ${CMAKE_BINARY_DIR}/gallery/index.html)
set(CMP_PROGRAMS RAST $<TARGET_FILE:rast_cli> OSMESA $<TARGET_FILE:rast-osmesa>)
file(MAKE_DIRECTORY ${CMP_OUT})

include(${CMAKE_CURRENT_LIST_DIR}/compare.cmake)

# rast-osmesa keeps some of Mesa's and LLVM's memory until exit: the same
# LeakSanitizer suppressions as tests/osmesa (Mesa's libraries only).
set(CMP_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/osmesa/lsan.supp:print_suppressions=0")

# The scenes: scenes/*.scene and tests/compare/scenes/*.scene. scenes/parts/ holds include fragments
# (objects without an image or camera, read through `include`), scenes/bench/
# the benchmark's scenes; neither is a picture to compare. The glob is redone
# whenever the build runs, so a new scene gets its test on the next build.
file(GLOB CMP_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.scene)
# tests/compare/scenes/ adds scenes that exist only to be compared: the ties
# of llvmpipe's rules that no shipped picture needs to show. Their names must
# not repeat one of scenes/.
file(GLOB CMP_TEST_SCENES CONFIGURE_DEPENDS ${CMP_DIR}/scenes/*.scene)
list(APPEND CMP_SCENES ${CMP_TEST_SCENES})
list(SORT CMP_SCENES)

add_test(NAME compare_prepare
  COMMAND bash -c "mkdir -p \"$1\" && date +%Y-%m-%dT%H:%M:%S.%N >\"$1/run-id\"" prepare ${CMP_OUT})
set_tests_properties(compare_prepare PROPERTIES LABELS compare FIXTURES_SETUP compare_run)

set(CMP_NAMES "")
foreach(scene IN LISTS CMP_SCENES)
  get_filename_component(name ${scene} NAME_WLE)
  string(APPEND CMP_NAMES "${name}\n")
  set(policy ${RAST_COMPARE_POLICY})
  set(note "")
  if(DEFINED RAST_COMPARE_OVERRIDE_${name})
    list(APPEND policy ${RAST_COMPARE_OVERRIDE_${name}})
    set(note "policy override: ${RAST_COMPARE_OVERRIDE_REASON_${name}}")
  endif()
  rast_compare(NAME compare_${name} SCENE ${scene} OUT ${CMP_OUT}/${name} ${CMP_PROGRAMS}
    NOTE "${note}" POLICY ${policy})
  set_tests_properties(compare_${name} PROPERTIES LABELS compare
    ENVIRONMENT "${CMP_ENV}" FIXTURES_REQUIRED compare_run TIMEOUT 300)
endforeach()

# The built-in scene (src/scene/default_scene.c), as `rast render` and
# rast-osmesa draw it given no scene file: the text of scenes/default.scene,
# compared like it, its labels masked (rast-osmesa draws none). Not in the
# gallery, which shows compare_default.
rast_compare(NAME compare_embedded-default OUT ${CMP_OUT}/embedded-default ${CMP_PROGRAMS}
  POLICY ${RAST_COMPARE_POLICY})
set_tests_properties(compare_embedded-default PROPERTIES LABELS compare
  ENVIRONMENT "${CMP_ENV}" FIXTURES_REQUIRED compare_run TIMEOUT 300)

# The stage scenes of `rast render --stages` (rast/stages.h): world.scene
# and cube.scene derived from a few scenes of scenes/ at test time, then
# compared like any other scene. compare_stages_<scene> writes them.
set(CMP_STAGE_SOURCES clip-all-six cube-perspective-solid culling lines-points lit-specular
  shading-flat-smooth)
foreach(src IN LISTS CMP_STAGE_SOURCES)
  set(dir ${CMP_OUT}/stages-of-${src})
  add_test(NAME compare_stages_${src}
    COMMAND $<TARGET_FILE:rast_cli> render ${PROJECT_SOURCE_DIR}/scenes/${src}.scene
      -o ${dir}.png --stages ${dir} -q)
  set_tests_properties(compare_stages_${src} PROPERTIES LABELS compare
    FIXTURES_SETUP stages_${src} FIXTURES_REQUIRED compare_run)
  foreach(kind world cube)
    set(name stage-${kind}-${src})
    string(APPEND CMP_NAMES "${name}\n")
    rast_compare(NAME compare_${name} SCENE ${dir}/${kind}.scene OUT ${CMP_OUT}/${name}
      ${CMP_PROGRAMS} POLICY ${RAST_COMPARE_POLICY})
    set_tests_properties(compare_${name} PROPERTIES LABELS compare
      ENVIRONMENT "${CMP_ENV}" FIXTURES_REQUIRED "compare_run;stages_${src}" TIMEOUT 300)
  endforeach()
  # depth.png is drawn from the z-buffer: rast's and OSMesa's buffers, as
  # 16-bit --depth-out pictures, under the same policy.
  rast_compare(NAME compare_stage-depth-${src} DEPTH SCENE ${PROJECT_SOURCE_DIR}/scenes/${src}.scene
    OUT ${CMP_OUT}/stage-depth-${src} ${CMP_PROGRAMS} POLICY ${RAST_COMPARE_POLICY})
  set_tests_properties(compare_stage-depth-${src} PROPERTIES LABELS compare
    ENVIRONMENT "${CMP_ENV}" TIMEOUT 300)
endforeach()

# The gallery reads the scene list written here, so the folders of scenes
# that were removed since are left out.
file(WRITE ${CMP_OUT}/scenes.list "${CMP_NAMES}")
string(REPLACE ";" " " CMP_POLICY_TEXT "${RAST_COMPARE_POLICY}")
add_test(NAME compare_gallery
  COMMAND bash ${CMP_DIR}/gallery.sh --compare-dir ${CMP_OUT} --out ${CMP_GALLERY}
    --policy "${CMP_POLICY_TEXT}" --scenes ${CMP_OUT}/scenes.list
    --catalogue ${PROJECT_SOURCE_DIR}/docs/scenes.md)
set_tests_properties(compare_gallery PROPERTIES LABELS compare FIXTURES_CLEANUP compare_run)

# The machinery's own tests: pass, fail and error paths, the gallery's page.
add_test(NAME compare_selftest
  COMMAND bash ${CMP_DIR}/selftest.sh ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND} ${PROJECT_SOURCE_DIR}
    $<TARGET_FILE:rast_cli> $<TARGET_FILE:rast-osmesa> $<TARGET_FILE:rast-diff>
    ${CMAKE_BINARY_DIR}/tests/compare-selftest)
set_tests_properties(compare_selftest PROPERTIES LABELS compare ENVIRONMENT "${CMP_ENV}")
