# Compile settings shared by every target of ours (not by third-party code).
function(thermolio_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Werror>)
  if(THERMOLIO_SANITIZE)
    # GCC's maybe-uninitialized analysis sees through the sanitizers' instrumentation and reports false
    # positives inside libstdc++ (std::regex's std::function at -O1); the release build keeps the warning.
    target_compile_options(${target} PRIVATE -fsanitize=${THERMOLIO_SANITIZE} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=${THERMOLIO_SANITIZE})
  endif()
endfunction()

# thermolio_library(NAME SOURCES... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
function(thermolio_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${THERMOLIO_SOURCE_DIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  thermolio_target_defaults(${name})
endfunction()

# thermolio_program(NAME SOURCES... LINK ...)
function(thermolio_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK})
  thermolio_target_defaults(${name})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()
