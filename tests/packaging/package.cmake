# cmake -DBUILD=build-folder -DDIR=scratch -P package.cmake
# The Debian package as a user installs it: cpack builds it from the build folder; it holds the
# executable, the bundled resources, the desktop entry with its icon and the MIME types of the
# database, grasp and world files; its entry is valid and its MIME types build a MIME database; its
# dependencies came from dpkg-shlibdeps; and the executable unpacked from it opens the sample world
# and database it carries.
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
execute_process(COMMAND "${CMAKE_CPACK_COMMAND}" -G DEB --config "${BUILD}/CPackConfig.cmake" -B "${DIR}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cpack failed (${rc}):\n${out}\n${err}")
endif()
file(GLOB packages "${DIR}/graspwright_*.deb")
list(LENGTH packages count)
if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected one graspwright_*.deb in ${DIR}, found: ${packages}\n${out}")
endif()
list(GET packages 0 deb)
message(STATUS "package: ${deb}")

execute_process(COMMAND dpkg-deb --contents "${deb}" OUTPUT_VARIABLE contents RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb --contents ${deb} failed")
endif()
message(STATUS "contents:\n${contents}")
foreach(path
        ./usr/bin/graspwright
        ./usr/share/applications/graspwright.desktop
        ./usr/share/mime/packages/graspwright.xml
        ./usr/share/icons/hicolor/scalable/apps/graspwright.svg
        ./usr/share/graspwright/databases/sample/index.xml
        ./usr/share/graspwright/samples/pen_grasp.gwworld.xml
        ./usr/share/graspwright/hands/trident/trident.gwhand.xml
        ./usr/share/graspwright/schema/graspwright.xsd
        ./usr/share/doc/graspwright/README.md)
    string(FIND "${contents}" " ${path}\n" at)
    if(at LESS 0)
        message(FATAL_ERROR "the package has no ${path}")
    endif()
endforeach()

execute_process(COMMAND dpkg-deb --field "${deb}" Package Version Depends Section OUTPUT_VARIABLE fields)
message(STATUS "fields:\n${fields}")
if(NOT fields MATCHES "Package: graspwright\n" OR NOT fields MATCHES "Section: science\n"
   OR NOT fields MATCHES "Depends: [^\n]*libqt6widgets6[^\n]*libxerces-c[^\n]*"
   OR NOT fields MATCHES "Depends: [^\n]*qt6-qpa-plugins")
    message(FATAL_ERROR "the package's fields lack the Qt and Xerces-C libraries or the platform plugins:\n${fields}")
endif()

file(MAKE_DIRECTORY "${DIR}/root")
execute_process(COMMAND dpkg-deb --extract "${deb}" "${DIR}/root" RESULT_VARIABLE rc)
execute_process(COMMAND desktop-file-validate "${DIR}/root/usr/share/applications/graspwright.desktop"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
    message(FATAL_ERROR "desktop-file-validate: ${out}${err}")
endif()
file(READ "${DIR}/root/usr/share/applications/graspwright.desktop" entry)
file(READ "${DIR}/root/usr/share/mime/packages/graspwright.xml" mime)
foreach(type world grasp database)
    if(NOT entry MATCHES "MimeType=[^\n]*application/x-graspwright-${type}\\+xml;"
       OR NOT mime MATCHES "<mime-type type=\"application/x-graspwright-${type}\\+xml\">")
        message(FATAL_ERROR "application/x-graspwright-${type}+xml is not both in the entry and the MIME types")
    endif()
endforeach()
if(NOT mime MATCHES "<root-XML namespaceURI=\"http://graspwright.org/xml/1\" localName=\"database\"/>")
    message(FATAL_ERROR "a database folder's index.xml is not known by its root element")
endif()

# The desktop's MIME database as update-mime-database builds it from the package's types: grasp
# files and worlds by their names, a database folder's index.xml by its root element.
execute_process(COMMAND ${CMAKE_COMMAND} -E env "XDG_DATA_DIRS=${DIR}/root/usr/share" XDG_DATA_HOME=
    update-mime-database "${DIR}/root/usr/share/mime" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "update-mime-database: ${err}")
endif()
file(READ "${DIR}/root/usr/share/mime/globs2" globs)
file(READ "${DIR}/root/usr/share/mime/XMLnamespaces" namespaces)
if(NOT globs MATCHES "60:application/x-graspwright-grasp\\+xml:\\*\\.gwgrasp\\.xml"
   OR NOT globs MATCHES "60:application/x-graspwright-world\\+xml:\\*\\.gwworld\\.xml"
   OR NOT namespaces MATCHES "http://graspwright.org/xml/1 database application/x-graspwright-database\\+xml")
    message(FATAL_ERROR "the MIME database lacks Graspwright's types:\n${globs}\n${namespaces}")
endif()

set(exe "${DIR}/root/usr/bin/graspwright")
execute_process(COMMAND "${exe}" --offscreen --size 640x400 --screenshot "${DIR}/sample.png"
    "${DIR}/root/usr/share/graspwright/samples/pen_grasp.gwworld.xml"
    "${DIR}/root/usr/share/graspwright/databases/sample/index.xml"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${DIR}/sample.png")
    message(FATAL_ERROR "the packaged graspwright did not open its sample (exit ${rc}):\n${out}\n${err}")
endif()
