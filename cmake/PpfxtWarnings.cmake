# ppfxt_set_warnings(target): -Wall -Wextra -Werror on the project's own code.
function(ppfxt_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()
