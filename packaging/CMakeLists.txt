# The Debian package: `cmake --build build/default --target package` writes
# houghfusion_<version>_amd64.deb with hf, houghfusion (when the window is built), the
# parameter presets, and for the window its desktop entry, AppStream metainfo and icons
# (SVG, and PNGs rendered from it at build time by rsvg-convert). Dependencies on shared
# libraries come from dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME houghfusion)
set(CPACK_PACKAGE_VENDOR "HoughFusion")
set(CPACK_PACKAGE_CONTACT "HoughFusion developers <houghfusion@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Teach a robot a new object from RGB-D video: KinectFusion annotation, GPU Hough forests, live detection")
set(CPACK_PACKAGE_DESCRIPTION "HoughFusion fuses RGB-D video into a KinectFusion model, places 3D boxes once, writes every frame's colour, depth, mask and object pose, trains a Hough forest on the GPU or the CPU, and detects objects live. It has a desktop window (houghfusion) and a command line (hf).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_STRIP_FILES ON)

install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/presets DESTINATION share/houghfusion)

if(HF_HAVE_QT)
  install(FILES houghfusion.desktop DESTINATION share/applications)
  install(FILES io.github.houghfusion.HoughFusion.metainfo.xml DESTINATION share/metainfo)
  install(FILES icons/houghfusion.svg DESTINATION share/icons/hicolor/scalable/apps)
  find_program(HF_RSVG_CONVERT rsvg-convert)
  if(HF_RSVG_CONVERT)
    set(_pngs)
    foreach(size 16 24 32 48 64 128 256 512)
      set(_png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}/houghfusion.png)
      add_custom_command(OUTPUT ${_png}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}
        COMMAND ${HF_RSVG_CONVERT} -w ${size} -h ${size} ${CMAKE_CURRENT_SOURCE_DIR}/icons/houghfusion.svg -o ${_png}
        DEPENDS icons/houghfusion.svg VERBATIM)
      install(FILES ${_png} DESTINATION share/icons/hicolor/${size}x${size}/apps)
      list(APPEND _pngs ${_png})
    endforeach()
    add_custom_target(hf_icons ALL DEPENDS ${_pngs})
  else()
    message(STATUS "rsvg-convert not found: the package gets the SVG icon only (apt install librsvg2-bin)")
  endif()
endif()

include(CPack)
