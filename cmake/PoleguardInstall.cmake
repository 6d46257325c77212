# `cmake --install` and the .deb (CPack): the processes and the user's tools in bin; configs, worlds
# and the Java jar in share/poleguard; poleguard_lcm_spy; a systemd unit for the robot's launch file;
# a udev rule for the Kinect. The launch files are installed with their programs taken from bin,
# relative to their root (share/poleguard), so that an installed tree runs wherever it is unpacked,
# and their logs in ${HOME}/.local/state/poleguard (the unit gives --log-dir /var/log/poleguard).
include(GNUInstallDirs)
set(POLEGUARD_DATA_DIR ${CMAKE_INSTALL_DATADIR}/poleguard)

install(TARGETS
  poleguard_sensor_driver poleguard_base_driver poleguard_emulated_pioneer poleguard_detector
  poleguard_calibrate poleguard_controller poleguard_launch poleguard_simulator poleguard_logplayer
  poleguard_viewer poleguard_teleop
  poleguard_keygen poleguard_send_goal poleguard_send_velocity poleguard_status poleguard_log_summary
  poleguard_latency_report poleguard_scenario_report poleguard_draw_world poleguard_pick_goal
  poleguard_fakenect_dump
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/plot_timeline.sh DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME poleguard_plot_timeline)
file(RELATIVE_PATH POLEGUARD_JAR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/poleguard/java)
configure_file(packaging/poleguard_lcm_spy.in ${CMAKE_BINARY_DIR}/packaging/poleguard_lcm_spy @ONLY)
install(PROGRAMS ${CMAKE_BINARY_DIR}/packaging/poleguard_lcm_spy DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_BINARY_DIR}/lcmtypes/poleguard_lcmtypes_java.jar DESTINATION ${POLEGUARD_DATA_DIR}/java)
install(DIRECTORY worlds DESTINATION ${POLEGUARD_DATA_DIR})
file(GLOB poleguard_plain_configs RELATIVE ${PROJECT_SOURCE_DIR} config/*.yaml)
list(FILTER poleguard_plain_configs EXCLUDE REGEX "config/launch_")
install(FILES ${poleguard_plain_configs} DESTINATION ${POLEGUARD_DATA_DIR}/config)

# The launch files: "build/<dir>/poleguard_x" is the installed bin/poleguard_x, from the root.
file(RELATIVE_PATH poleguard_bin_from_root ${CMAKE_INSTALL_FULL_DATADIR}/poleguard ${CMAKE_INSTALL_FULL_BINDIR})
file(GLOB poleguard_launch_files ${PROJECT_SOURCE_DIR}/config/launch_*.yaml)
foreach(launch_file ${poleguard_launch_files})
  get_filename_component(name ${launch_file} NAME)
  file(READ ${launch_file} text)
  string(REGEX REPLACE "#   build/[a-z_]+/(poleguard_[a-z_]+)" "#   \\1" text "${text}")
  string(REGEX REPLACE "build/[a-z_]+/(poleguard_[a-z_]+)" "${poleguard_bin_from_root}/\\1" text "${text}")
  string(REGEX REPLACE "\nlog_dir: out/launch[^\n]*" "\nlog_dir: \"\${HOME}/.local/state/poleguard\"   # or --log-dir" text "${text}")
  file(WRITE ${CMAKE_BINARY_DIR}/packaging/config/${name} "${text}")
  install(FILES ${CMAKE_BINARY_DIR}/packaging/config/${name} DESTINATION ${POLEGUARD_DATA_DIR}/config)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${poleguard_launch_files})

# The unit names the programs by absolute path: made at install time, from the prefix installed to
# (`--prefix`, or /usr in the .deb).
install(CODE "
  set(POLEGUARD_BIN_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(POLEGUARD_CONFIG_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/poleguard/config\")
  configure_file(${PROJECT_SOURCE_DIR}/packaging/poleguard.service.in ${CMAKE_BINARY_DIR}/packaging/unit/poleguard.service @ONLY)
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\" TYPE FILE
       FILES ${CMAKE_BINARY_DIR}/packaging/unit/poleguard.service)")
install(FILES packaging/60-poleguard-kinect.rules DESTINATION lib/udev/rules.d)

# cpack -G DEB: poleguard_<version>_<arch>.deb, its dependencies found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME poleguard)
set(CPACK_PACKAGE_CONTACT "poleguard developers <poleguard@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Reactive obstacle avoidance for a Pioneer with a Kinect, over LCM")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "liblcm-bin, freenect")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "liblcm-java, default-jre, gnuplot-nox")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
