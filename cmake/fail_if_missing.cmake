# For the documentation checks: fails with HEADLINE and one line per item of
# the list MISSING, when it is not empty.
function(fail_if_missing headline missing)
  if(missing)
    list(REMOVE_DUPLICATES missing)
    list(JOIN missing "\n  " lines)
    message(FATAL_ERROR "${headline}\n  ${lines}")
  endif()
endfunction()
