# Compiler warnings and sanitizers, applied target by target.
set(RAST_WARNING_FLAGS
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wstrict-prototypes -Wmissing-prototypes -Wold-style-definition
  -Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla -Wformat=2
  -Wundef)

# ThreadSanitizer keeps its own shadow memory and cannot share a program
# with AddressSanitizer: each has its own build (presets sanitize and tsan).
if(RAST_SANITIZE AND RAST_SANITIZE_THREAD)
  message(FATAL_ERROR "RAST_SANITIZE and RAST_SANITIZE_THREAD cannot both be ON: "
                      "ThreadSanitizer does not combine with AddressSanitizer; "
                      "configure them in separate build trees (presets sanitize and tsan)")
endif()

if(RAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(RAST_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

function(rast_set_warnings target)
  target_compile_options(${target} PRIVATE ${RAST_WARNING_FLAGS})
  if(RAST_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Tests use cmocka's macros, whose integer casts trip -Wconversion; everything
# else stays as strict as the library.
function(rast_set_test_warnings target)
  target_compile_options(${target} PRIVATE ${RAST_WARNING_FLAGS} -Wno-conversion
                         -Wno-missing-prototypes)
  if(RAST_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
