# SPDX-License-Identifier: GPL-3.0-or-later
# Optimised builds, which the Debian package is made from, take Debian's hardening flags from
# dpkg-buildflags (fortified functions, stack protector, read-only relocations, immediate
# binding), as Debian's own packages do. Optimisation and debug flags stay the build type's.
option(CABLECELL_HARDENING "Add the hardening flags of dpkg-buildflags to optimised builds" ON)
find_program(CABLECELL_DPKG_BUILDFLAGS dpkg-buildflags)
if(CABLECELL_HARDENING AND CABLECELL_DPKG_BUILDFLAGS AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$"
   AND NOT CABLECELL_SANITIZE AND NOT CABLECELL_TSAN AND NOT CABLECELL_FUZZ)
  foreach(kind CPPFLAGS CXXFLAGS LDFLAGS)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env DEB_BUILD_MAINT_OPTIONS=hardening=+all
                            ${CABLECELL_DPKG_BUILDFLAGS} --get ${kind}
                    OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE)
    separate_arguments(flags UNIX_COMMAND "${flags}")
    list(FILTER flags EXCLUDE REGEX "^-(g|O[0-9s]?|ffile-prefix-map=.*|fdebug-prefix-map=.*)$")
    if(kind STREQUAL "LDFLAGS")
      add_link_options(${flags})
    else()
      add_compile_options(${flags})
    endif()
  endforeach()
endif()
