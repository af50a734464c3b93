# Debian packages with CPack (`cpack -G DEB` in the build folder, or scripts/make-deb.sh):
#   mcsp_<version>_amd64.deb      the programs, scenarios and models, DDS profiles, the DDS
#                                 Security kit script, the worker units, the viewer page;
#                                 depends on Debian 12's runtime libraries (dpkg-shlibdeps)
#   mcsp-dev_<version>_amd64.deb  the static libraries, headers and CMake package
#                                 (find_package(mcsp)); depends on the -dev packages they link
# Both install under /usr. Binaries are stripped (their debug information stays in the build).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME mcsp)
set(CPACK_PACKAGE_VENDOR "mcsp developers")
set(CPACK_PACKAGE_CONTACT "mcsp maintainers <maintainers@users.noreply.mcsp.example>")
# Each package's description (no CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPack would put it before
# both as their synopsis): the synopsis line, then the extended description in lines of
# at most 80 characters (Debian's rule; CPack does not wrap).
set(mcsp_about
    "mcsp plans sequences of contact stances for humanoids, fingers and
manipulated objects (Bouyarmane and Kheddar, ICRA 2011): each transition has
a posture in static equilibrium within friction, joint and torque limits,
free of collisions. A coordinator runs the search; agents and joint solver
workers evaluate postures over Eclipse Cyclone DDS, on one host or many.")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "distributed multi-contact stance planner for robots
${mcsp_about}
This package holds the programs, the paper's scenarios and models, the DDS
profiles and the systemd units of worker pools.")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION
    "distributed multi-contact stance planner for robots - development files
${mcsp_about}
This package holds the static libraries, headers and CMake package
(find_package(mcsp): mcsp::core, mcsp::io, mcsp::solver, mcsp::planner).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME mcsp)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# make-security.sh runs openssl; the DDS Security plugins come with libddsc0debian (shlibdeps).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "openssl")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/deploy/debian/postinst ${PROJECT_SOURCE_DIR}/deploy/debian/postrm)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME mcsp-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "mcsp (= ${PROJECT_VERSION}), cmake, pkg-config, libeigen3-dev, coinor-libipopt-dev, \
liburdfdom-dev, libfcl-dev, libassimp-dev, libqhull-dev, libtinyxml-dev, liblapack-dev, \
libprotobuf-dev, nlohmann-json3-dev")
include(CPack)
