# What `cmake --install build --prefix P` (and the .deb, P = /usr) puts where:
#   P/bin/silo                                 the program (the default scene is compiled in)
#   P/share/silo/scenes/*.toml, sweeps/*.toml  assets/ (a sweep's `scene = "../scenes/X.toml"` still resolves)
#   P/share/silo/examples/tiny.toml            a 300-sphere scene that runs in seconds (tests/app/scenes/)
#   P/share/doc/silo/README.md, docs/*.md, docs/images/, docs/examples/   the docs, laid out as in the tree so their links work
# silo finds P/share/silo from its own path (app/data_dir.h), so keep DATADIR = share next to BINDIR = bin.
# At run time it also needs, from outside: ffmpeg in PATH (movies) and fonts-dejavu-core's DejaVuSans
# (labels; render/scene_drawer.cpp): the .deb depends on both (cmake/package_deb.cmake).
include(GNUInstallDirs)
install(TARGETS silo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenes ${PROJECT_SOURCE_DIR}/assets/sweeps
        DESTINATION ${CMAKE_INSTALL_DATADIR}/silo FILES_MATCHING PATTERN "*.toml")
install(FILES ${PROJECT_SOURCE_DIR}/tests/app/scenes/tiny.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/silo/examples)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
file(GLOB silo_doc_pages ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${silo_doc_pages} DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images ${PROJECT_SOURCE_DIR}/docs/examples DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
