udil_add_test(NAME embedding_tests SOURCES task_relevant_embedding_test.cpp TIMEOUT 120)
target_include_directories(embedding_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)

# The code block of docs/embedding.md, compiled and run so the documentation cannot rot.
file(READ ${PROJECT_SOURCE_DIR}/docs/embedding.md embedding_doc)
string(REGEX MATCH "```cpp\n(.*)\n```\n\n\\(This block" embedding_doc_block "${embedding_doc}")
string(REGEX REPLACE "^```cpp\n" "" embedding_doc_code "${embedding_doc_block}")
string(REGEX REPLACE "\n```\n\n\\(This block$" "\n" embedding_doc_code "${embedding_doc_code}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedding_docs_example.cpp CONTENT "${embedding_doc_code}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/embedding.md)
add_executable(embedding_docs_example ${CMAKE_CURRENT_BINARY_DIR}/embedding_docs_example.cpp)
target_link_libraries(embedding_docs_example PRIVATE udil::udil udil_dev_options)
add_test(NAME embedding_docs_example COMMAND embedding_docs_example)
set_tests_properties(embedding_docs_example PROPERTIES PASS_REGULAR_EXPRESSION "I = 0.524683 nats.*f keeps 2 of 6 dimensions")
