# runtime/app: the commands' option parser (ttb_options), the registry and its
# cache, the run job.
add_executable(test_options test_options.c)
set_target_properties(test_options PROPERTIES C_EXTENSIONS OFF)
target_link_libraries(test_options PRIVATE ttb_app)
target_include_directories(test_options PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME app_options COMMAND test_options)

# The registry (generate, compile, cache, load) and the run job over the
# hand-written models of tests/lib and the stand-in generator.
foreach(area registry run)
  ttb_runtime_test(${area})
endforeach()

# Tampering with the model cache (cache_tamper.sh) through the real generator.
# (hostile_*: the names they had in tests/hostile, the corpus they belong to.)
add_test(NAME hostile_cache_tampering
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cache_tamper.sh $<TARGET_FILE:ttb>
    ${CMAKE_SOURCE_DIR}/tests/commands/variant.lua ${CMAKE_CURRENT_BINARY_DIR}/cache_tampering)

# The cache's key is everything a model's code depends on (the user's blocks
# found by runtime/os/ttb_blocks); its folders and temporaries cannot be
# turned against it (cache_key.sh).
add_test(NAME hostile_cache_key
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cache_key.sh $<TARGET_FILE:ttb>
    ${CMAKE_SOURCE_DIR}/tests/hostile/models/user_block.lua
    ${CMAKE_SOURCE_DIR}/tests/commands/variant.lua ${CMAKE_CURRENT_BINARY_DIR}/cache_key)
