# DDS types, generated at build time by Cyclone's idlc (C backend: no C++ binding is packaged).
include(${CycloneDDS_DIR}/idlc/Generate.cmake OPTIONAL RESULT_VARIABLE _idlc_generate)
if(NOT _idlc_generate)
  message(FATAL_ERROR "CycloneDDS idlc/Generate.cmake not found (install cyclonedds-dev and cyclonedds-tools)")
endif()

# thermolio_idl_library(TARGET IDL_FILE TEXT_FUNCTION): the C types of IDL_FILE (idlc) and the IDL text itself,
# embedded for MCAP schemas (encoding "omgidl") as thermolio::idl::TEXT_FUNCTION().
function(thermolio_idl_library target idl_name text_function)
  get_filename_component(stem ${idl_name} NAME_WE)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${idl_name})
  idlc_generate(TARGET ${target}_c FILES ${idl} WARNINGS no-implicit-extensibility)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl})
  file(READ ${idl} text)
  set(text_cpp ${CMAKE_CURRENT_BINARY_DIR}/${stem}_idl_text.cpp)
  file(WRITE ${text_cpp}
    "// Generated from idl/${idl_name} by idl/CMakeLists.txt; do not edit.\n"
    "#include \"idl/IdlText.hpp\"\n"
    "namespace thermolio::idl {\n"
    "std::string_view ${text_function}() {\n  static constexpr char text[] = R\"thermolio_idl(${text})thermolio_idl\";\n"
    "  return {text, sizeof(text) - 1};\n}\n}  // namespace thermolio::idl\n")
  add_library(${target} STATIC ${text_cpp})
  # "idl/${stem}.h" resolves to the generated header in the build tree.
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${THERMOLIO_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}>)
  # idlc_generate makes an INTERFACE library whose sources would be compiled again into every consumer:
  # link it privately so the generated C is compiled once, here.
  # The generated header stays an interface source: consumers then wait for idlc before compiling.
  target_link_libraries(${target} PRIVATE ${target}_c PUBLIC CycloneDDS::ddsc)
  target_sources(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/${stem}.h>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

thermolio_idl_library(thermolio_idl thermolio.idl idl_text)
# Foxglove's own message schemas, for `thermolio-analyze foxglove` (only it links them).
thermolio_idl_library(thermolio_foxglove_idl foxglove.idl foxglove_idl_text)
