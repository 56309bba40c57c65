# rast-diff: compares two PNG images under the project's tolerance policy
# (docs/rast-diff.md). The comparison itself lives in the library
# (rast/diff.h) so tests can call it directly.
add_executable(rast-diff main.c options.c)
target_link_libraries(rast-diff PRIVATE rast_internal rast_args)
rast_set_warnings(rast-diff)
