# The installable library: `cmake --install build --prefix P` puts the hf_* libraries, their headers
# (include/handforge/<folder>/…, the same paths as in the tree), the executables, an exported CMake
# package (`find_package(handforge)` gives handforge::hf_core, handforge::hf_loaders, …) and a
# pkg-config file for the dataset layer (handforge-datasets.pc) under P.
# The libraries are found by walking the source folders (tests/ and bench/ excluded), so a new
# family's library is installed without a line here.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

function(handforge_collect_targets dir out_libraries out_executables)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  set(libraries ${${out_libraries}})
  set(executables ${${out_executables}})
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(t MATCHES "^hf_" AND type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|INTERFACE_LIBRARY)$")
      list(APPEND libraries ${t})
    elseif(t MATCHES "^hf-" AND type STREQUAL "EXECUTABLE")
      list(APPEND executables ${t})
    endif()
  endforeach()
  foreach(sub IN LISTS subdirs)
    if(NOT sub MATCHES "/(tests|bench)(/|$)")
      handforge_collect_targets("${sub}" libraries executables)
    endif()
  endforeach()
  set(${out_libraries} ${libraries} PARENT_SCOPE)
  set(${out_executables} ${executables} PARENT_SCOPE)
endfunction()

set(handforge_libraries "")
set(handforge_executables "")
handforge_collect_targets("${PROJECT_SOURCE_DIR}" handforge_libraries handforge_executables)

install(TARGETS ${handforge_libraries} EXPORT handforgeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/handforge/objects
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/handforge)
install(TARGETS ${handforge_executables} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(folder datasets models labeling train eval)
  install(DIRECTORY ${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/handforge
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h" PATTERN "bench" EXCLUDE)
endforeach()
install(FILES LICENSE THIRD_PARTY_NOTICES.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handforge)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/handforge)
install(EXPORT handforgeTargets NAMESPACE handforge:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/handforgeConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/handforgeConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/handforgeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/handforgeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/handforgeConfigVersion.cmake
        DESTINATION ${config_dir})

file(RELATIVE_PATH HF_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(${PROJECT_SOURCE_DIR}/cmake/handforge-datasets.pc.in ${CMAKE_CURRENT_BINARY_DIR}/handforge-datasets.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/handforge-datasets.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
