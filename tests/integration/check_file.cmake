# Checks the text of a file an earlier test wrote (-D FILE, FILE_MATCH: |-separated regular
# expressions that must all match).
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${FILE} was not written")
endif()
file(READ "${FILE}" content)
string(REPLACE "|" ";" patterns "${FILE_MATCH}")
foreach(pattern IN LISTS patterns)
  if(NOT content MATCHES "${pattern}")
    message(FATAL_ERROR "${FILE} does not match \"${pattern}\"")
  endif()
endforeach()
