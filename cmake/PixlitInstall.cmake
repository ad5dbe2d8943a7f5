# install(EXPORT) so that find_package(pixlit) gives pixlit::pixlit and each module target.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_pixlit_modules GLOBAL PROPERTY PIXLIT_MODULE_TARGETS)
install(TARGETS ${_pixlit_modules} pixlit EXPORT pixlitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(_dir platform core raster lighting)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${_dir}/include)   # a module may not have public headers yet
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
install(FILES ${PIXLIT_GENERATED_INCLUDE_DIR}/pixlit/config.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pixlit)
install(EXPORT pixlitTargets NAMESPACE pixlit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pixlit)
if(PIXLIT_THREADS)
  set(PIXLIT_CONFIG_EXTRA_DEPS "find_dependency(Threads)")
else()
  set(PIXLIT_CONFIG_EXTRA_DEPS "")
endif()
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/pixlitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pixlitConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pixlit)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pixlitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pixlitConfig.cmake ${PROJECT_BINARY_DIR}/pixlitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pixlit)
