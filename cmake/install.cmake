# cmake --install build --prefix DIR: a relocatable tree
#   bin/ttb, bin/ttbgen              the programs (they find the rest relative to themselves)
#   share/ttb/models                 the building-block library and the shipped models' files
#   include/ttb                      libttb's headers (include/ttb/models: the shipped models')
#   lib/libttb.a ...                 libttb, ttb_models (the shipped models), ttb_app and
#                                    the ttb_registry, ttb_os and ttb_plot it links
#   lib/pkgconfig/ttb.pc             pkg-config --cflags --libs ttb
#   lib/cmake/ttb/ttbConfig.cmake    find_package(ttb): ttb::ttb, ttb::models, ttb::app
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ttb ttbgen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ttb/models
  FILES_MATCHING PATTERN "*.lua")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/ttb/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ttb
  FILES_MATCHING PATTERN "*.h")
install(FILES runtime/app/ttb_registry.h runtime/os/ttb_paths.h runtime/plot/ttb_plot.h
  runtime/plot/ttb_figure.h runtime/app/ttb_run.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ttb)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/generated/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ttb/models
  FILES_MATCHING PATTERN "*.h")
install(TARGETS ttb_kernels libttb ttb_models ttb_os ttb_plot ttb_registry ttb_app EXPORT ttbTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT ttbTargets NAMESPACE ttb:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ttb)
set_target_properties(libttb PROPERTIES EXPORT_NAME ttb)
set_target_properties(ttb_models PROPERTIES EXPORT_NAME models)
set_target_properties(ttb_os PROPERTIES EXPORT_NAME os)
set_target_properties(ttb_plot PROPERTIES EXPORT_NAME plot)
set_target_properties(ttb_registry PROPERTIES EXPORT_NAME registry)
set_target_properties(ttb_app PROPERTIES EXPORT_NAME app)

string(REPLACE ";" " " TTB_SUNDIALS_COMPONENTS_LIST "${TTB_SUNDIALS_COMPONENTS}")
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/ttbConfig.cmake.in
  ${CMAKE_BINARY_DIR}/ttbConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ttb)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ttbConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ttbConfig.cmake ${CMAKE_BINARY_DIR}/ttbConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ttb)

# pkg-config: the prefix is taken from the .pc file's own place, so the tree
# may move (pcfiledir).
string(REPLACE ";" " " TTB_PC_SANITIZE "${TTB_SANITIZE_FLAGS}")
file(RELATIVE_PATH TTB_PC_UP /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${CMAKE_SOURCE_DIR}/cmake/ttb.pc.in ${CMAKE_BINARY_DIR}/ttb.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/ttb.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
