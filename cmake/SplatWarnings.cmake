# splat_warnings(target): the project's warning set, errors with SPLAT_WERROR (CI).
function(splat_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${SPLAT_WERROR}>:-Werror>)
endfunction()
