# For the cmake -P test scripts: udil_defaults(NAME=VALUE ...) sets each NAME the caller did not
# pass with -D to its VALUE.
macro(udil_defaults)
  foreach(setting ${ARGN})
    string(REPLACE "=" ";" setting "${setting}")
    list(GET setting 0 name)
    list(GET setting 1 default)
    if(NOT DEFINED ${name})
      set(${name} ${default})
    endif()
  endforeach()
endmacro()
