# python/: the `graspwright` Python module (pybind11) over the model library: a robot program in
# Python reads databases, grasp files, hands and objects with it (docs/python.md). It goes into
# build/python; `cmake --install` puts it into the Python's site-packages under the prefix.
# Debian's Python first: its python3-numpy and python3-pytest are where the tests look.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(graspwright_python NO_EXTRAS graspwright_module.cpp) # no LTO: builds stay fast
set_target_properties(graspwright_python PROPERTIES OUTPUT_NAME graspwright
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(graspwright_python PRIVATE graspwright::model graspwright_warnings)

# Debian's own scheme (lib/python3/dist-packages, where /usr/bin/python3 looks under /usr), else
# the plain POSIX one, relative to the install prefix.
execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'; print(sysconfig.get_path('platlib', s, vars={'platbase': '', 'base': ''}).lstrip('/'))"
    OUTPUT_VARIABLE GW_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS graspwright_python LIBRARY DESTINATION ${GW_PYTHON_SITE})
set(GW_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the Python the module is built for, for its tests")
