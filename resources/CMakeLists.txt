include(GNUInstallDirs)
install(FILES keypose-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES keypose-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
