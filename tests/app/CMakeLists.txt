# runtime/app: the commands' option parser (ttb_options).
add_executable(test_options test_options.c)
set_target_properties(test_options PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_options PRIVATE ttb_app)
target_include_directories(test_options PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME app_options COMMAND test_options)
