include(GNUInstallDirs)
install(FILES keypose-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES keypose-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The AppStream id is reverse-DNS; the file is named after it, as software centres expect.
install(FILES keypose-studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo
        RENAME org.keyposestudio.KeyposeStudio.metainfo.xml)
install(FILES keypose-studio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME keypose-studio.xml)
