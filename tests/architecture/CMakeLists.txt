# The folders of src/ include only the layers below them (docs/architecture.md).
add_test(NAME architecture.include_directions
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_directions_test.py ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(architecture.include_directions PROPERTIES LABELS unit)
