# thermolio_aravis: Aravis 0.8 (GigE Vision), for the camera driver and the simulated camera.
#
# Aravis 0.8's pkg-config file names libusb-1.0 under Requires.private, and pkg-config then refuses the
# whole package when libusb-1.0-0-dev is absent (deploy/install-deps.sh installs it), though linking the
# shared library needs nothing of libusb: then fall back to the header and library, with GLib from pkg-config.
if(NOT TARGET thermolio_aravis)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ARAVIS QUIET IMPORTED_TARGET GLOBAL aravis-0.8)
  add_library(thermolio_aravis INTERFACE IMPORTED GLOBAL)
  if(ARAVIS_FOUND)
    target_link_libraries(thermolio_aravis INTERFACE PkgConfig::ARAVIS)
  else()
    pkg_check_modules(ARAVIS_GLIB REQUIRED IMPORTED_TARGET GLOBAL glib-2.0 gobject-2.0 gio-2.0)
    find_path(ARAVIS_INCLUDE_DIR arv.h PATH_SUFFIXES aravis-0.8 REQUIRED)
    find_library(ARAVIS_LIBRARY aravis-0.8 REQUIRED)
    target_include_directories(thermolio_aravis SYSTEM INTERFACE ${ARAVIS_INCLUDE_DIR})
    target_link_libraries(thermolio_aravis INTERFACE ${ARAVIS_LIBRARY} PkgConfig::ARAVIS_GLIB)
  endif()
endif()
