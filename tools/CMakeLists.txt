# Tools beside the renderer. Each lives in its own folder.
foreach(tool rast-diff rast-osmesa rast-bench meshgen)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
