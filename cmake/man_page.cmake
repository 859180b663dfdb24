# skinforge.1 from the program's help: `skinforge --help` and --version
# through help2man, with each command's `skinforge CMD --help` as a section
# of its own (help2man's --include). Run as cmake -P with SKINFORGE (the
# program), HELP2MAN and OUTPUT. The commands are those --help lists, so a
# new command needs no change here.
execute_process(COMMAND ${SKINFORGE} --help RESULT_VARIABLE result OUTPUT_VARIABLE usage)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${SKINFORGE} --help failed")
endif()
# The lines of usage's "commands:" list: two spaces, the name, two spaces.
string(REGEX MATCHALL "\n  [a-z]+  " commands "${usage}")
list(TRANSFORM commands STRIP)
if(NOT commands)
  message(FATAL_ERROR "no commands in ${SKINFORGE} --help")
endif()

set(include_text "[NAME]\nskinforge \\- procedural skin materials, rendered in real time\n")
foreach(command IN LISTS commands)
  execute_process(COMMAND ${SKINFORGE} ${command} --help RESULT_VARIABLE result
                  OUTPUT_VARIABLE help)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${SKINFORGE} ${command} --help failed")
  endif()
  # Verbatim in the page (.nf keeps the columns): roff's escape and
  # control characters quoted, and '-' as a minus so options copy as typed.
  string(REPLACE "\\" "\\e" help "${help}")
  string(REPLACE "-" "\\-" help "${help}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" help "${help}")
  string(TOUPPER "${command}" title)
  string(APPEND include_text "[SKINFORGE ${title}]\n.nf\n${help}.fi\n")
endforeach()
get_filename_component(work ${OUTPUT} DIRECTORY)
file(WRITE ${work}/skinforge.h2m "${include_text}")
execute_process(COMMAND ${HELP2MAN} --no-info --section 1 --include ${work}/skinforge.h2m
                        --output ${OUTPUT} ${SKINFORGE}
                RESULT_VARIABLE result ERROR_VARIABLE error)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "help2man failed: ${error}")
endif()
