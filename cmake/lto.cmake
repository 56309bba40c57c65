# Link-time optimisation for the programs whose speed is measured (rast and
# rast-bench), in Release builds: the pipeline calls small helpers of the
# maths layer (a point times a matrix, a vector's constructor) once or twice
# per vertex, and only the link sees across the files. It changes no result:
# every file keeps -ffp-contract=off and no option that reorders
# arithmetic, and the same_bytes tests and the OSMesa comparison run on
# this build. geometry.scene: about 7 % fewer instructions a frame.
#
# RAST_LTO=ON|OFF (default ON where the compiler supports it).
#
# The library's objects are "fat": they hold ordinary code beside the
# compiler's intermediate form, so every other program and test of the tree,
# and a project linking an installed librast.a with any toolchain, links
# them as usual without optimising at link time.
include(CheckIPOSupported)
check_ipo_supported(RESULT rast_ipo_supported OUTPUT rast_ipo_output LANGUAGES C)
option(RAST_LTO "Link-time optimisation of rast and rast-bench in Release builds"
       ${rast_ipo_supported})
if(RAST_LTO AND NOT rast_ipo_supported)
  message(WARNING "RAST_LTO: this compiler cannot optimise at link time: ${rast_ipo_output}")
  set(RAST_LTO OFF)
endif()

# The library target `target`: optimisable at link time, with fat objects.
function(rast_lto_library target)
  if(RAST_LTO AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
    set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-ffat-lto-objects>)
  endif()
endfunction()

# The program `target`: optimised at link time with the library.
function(rast_lto_program target)
  if(RAST_LTO AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
    set_property(TARGET ${target} PROPERTY INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
  endif()
endfunction()
