# Tools beside the renderer. Each lives in its own folder.
#
# rast-diff is built with the tools or with the tests (the image tests judge
# with it). The others only with RAST_BUILD_TOOLS; rast-osmesa and rast-bench
# also need OSMesa (RAST_HAVE_OSMESA, cmake/osmesa.cmake).
set(rast_tools rast-diff)
if(RAST_BUILD_TOOLS)
  list(APPEND rast_tools meshgen)
  if(RAST_HAVE_OSMESA)
    list(APPEND rast_tools rast-osmesa rast-bench)
  endif()
endif()
foreach(tool IN LISTS rast_tools)
  add_subdirectory(${tool})
endforeach()
