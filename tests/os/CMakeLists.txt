# runtime/os: the signal handlers (ttb_interrupt) and the children they end
# (ttb_spawn): a run interrupted while it writes keeps the previous results
# and leaves no temporary (interrupt.sh; hostile_interrupted_run, the name it
# had in tests/hostile). The cache's use of ttb_blocks is tests/app's
# hostile_cache_key.
add_test(NAME hostile_interrupted_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:ttb>
    ${CMAKE_CURRENT_BINARY_DIR}/interrupted_run)
