# bagnold_warnings(target): project warnings, applied privately so consumers
# of our headers never inherit them.
function(bagnold_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()
