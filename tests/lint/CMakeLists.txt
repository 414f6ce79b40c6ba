# The include-versus-link check (scripts/check-links.py) on the project's own targets, and on
# fixtures where it must refuse an include of a library that is not linked, or linked only
# privately by what is linked.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check ${PROJECT_SOURCE_DIR}/scripts/check-links.py)
set(links ${PROJECT_SOURCE_DIR}/tests/fixtures/links)
add_test(NAME lint_include_links
         COMMAND ${Python3_EXECUTABLE} ${check} ${CMAKE_BINARY_DIR}/lintel-targets.json)
add_test(NAME lint_include_links_accepts_public_through_a_link
         COMMAND ${Python3_EXECUTABLE} ${check} ${links}/declared.json)
foreach(kind undeclared private)
  add_test(NAME lint_include_links_refuses_${kind}
           COMMAND sh -c "out=$(\"$0\" \"$1\" \"$2\"); rc=$?; printf '%s\\n' \"$out\"; [ $rc -eq 1 ] && [ \"$out\" = 'a/a.cpp:2: lib_a includes b/b.h (of lib_b), which it does not link' ]"
                   ${Python3_EXECUTABLE} ${check} ${links}/${kind}.json)
endforeach()
