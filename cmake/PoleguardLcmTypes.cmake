# poleguard_add_lcmtypes(<target> JAR <jar-target> FILES <a.lcm> ...)
#
# LCM 1.3.1 ships no CMake support, so this runs lcm-gen at build time:
#  - an INTERFACE library <target> whose include directory holds the generated C++ headers
#    (#include "poleguard/depth_image_t.hpp");
#  - a jar <jar-target>.jar of the generated Java classes, for lcm-spy's CLASSPATH.
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)
find_package(Java 1.8 COMPONENTS Development REQUIRED)
include(UseJava)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java REQUIRED)

function(poleguard_add_lcmtypes target)
  cmake_parse_arguments(ARG "" "JAR;PACKAGE" "FILES" ${ARGN})
  set(cpp_dir "${CMAKE_CURRENT_BINARY_DIR}/lcmgen/cpp")
  set(java_dir "${CMAKE_CURRENT_BINARY_DIR}/lcmgen/java")
  set(headers)
  set(java_sources)
  foreach(lcm_file IN LISTS ARG_FILES)
    get_filename_component(type_name "${lcm_file}" NAME_WE)
    get_filename_component(lcm_path "${lcm_file}" ABSOLUTE)
    set(header "${cpp_dir}/${ARG_PACKAGE}/${type_name}.hpp")
    set(java_source "${java_dir}/${ARG_PACKAGE}/${type_name}.java")
    add_custom_command(
      OUTPUT "${header}" "${java_source}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${cpp_dir}" "${java_dir}"
      COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-std c++11 --cpp-hpath "${cpp_dir}"
              --java --jpath "${java_dir}" "${lcm_path}"
      DEPENDS "${lcm_path}"
      COMMENT "lcm-gen ${type_name}"
      VERBATIM)
    list(APPEND headers "${header}")
    list(APPEND java_sources "${java_source}")
  endforeach()

  add_custom_target(${target}_generate DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} SYSTEM INTERFACE "${cpp_dir}")

  if(ARG_JAR)
    add_jar(${ARG_JAR} SOURCES ${java_sources} INCLUDE_JARS "${LCM_JAR}" OUTPUT_NAME ${ARG_JAR})
  endif()
endfunction()
