# libskinforge.a as one relocatable object whose only global symbols are
# those libskinforge.so exports (the sf_ API): run by CMakeLists.txt
# (cmake/install.cmake) as cmake -P with OUTPUT, OBJECTS (a file listing
# the library's objects), GLAD (glad's archive), SHARED (the shared
# library), LD, NM, OBJCOPY and AR.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT result EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${command}: ${out}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(STRINGS ${OBJECTS} objects)
get_filename_component(work ${OUTPUT} DIRECTORY)
set(combined ${work}/libskinforge-combined.o)
set(object ${work}/libskinforge.o)
set(keep ${work}/libskinforge-api.symbols)

# The API: what the shared library's version script left global.
run(${NM} -D --defined-only ${SHARED})
string(REGEX MATCHALL "[ \n][A-Za-z] sf_[A-Za-z0-9_]+" symbols "${run_output}")
list(TRANSFORM symbols REPLACE "^[ \n][A-Za-z] " "")
list(JOIN symbols "\n" text)
file(WRITE ${keep} "${text}\n")

# glad's objects whole: the library's own loader goes inside, made local.
run(${LD} -r -o ${combined} ${objects} --whole-archive ${GLAD} --no-whole-archive)
# --keep-global-symbols makes every other defined global local (undefined
# ones, the libraries it needs, stay as they are); --localize-hidden also
# covers what the list would miss. The C++ bridges' template code comes in
# COMDAT groups, which the final link merges by name even when their
# symbols are local: a C++ program's own std::shared_ptr code would
# replace ours and leave our local references pointing into discarded
# sections. Without the groups the library keeps its private copies, as
# libskinforge.so does.
run(${OBJCOPY} --localize-hidden --keep-global-symbols=${keep} --remove-section=.group
    ${combined} ${object})
file(REMOVE ${OUTPUT} ${combined})
run(${AR} rcs ${OUTPUT} ${object})
file(REMOVE ${object})
