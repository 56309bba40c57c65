# Compiler warnings and sanitizers, applied target by target.
set(RAST_WARNING_FLAGS
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wstrict-prototypes -Wmissing-prototypes -Wold-style-definition
  -Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla -Wformat=2
  -Wundef)

if(RAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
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
