<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: FSFAP -->
<component type="desktop-application">
  <id>invalid.example.cablecell</id>
  <metadata_license>FSFAP</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Cablecell</name>
  <summary>Design workcells for reconfigurable suspended cable robots</summary>
  <description>
    <p>
      Cablecell designs workcells for large suspended cable-driven parallel robots whose cable
      exit points ride in pairs on mobile bases along two overhead bridge cranes.
    </p>
    <p>
      It computes the bounds on the reconfiguration parameters over a discretised performance
      set (wrench feasibility and cable interference), the offline optimum, online
      reconfiguration along a trajectory and the energy of each, and exports controller
      packages. The designer shows the cell in 3D; the command line, cablecell, runs the same
      analyses in scripts.
    </p>
  </description>
  <launchable type="desktop-id">cablecell.desktop</launchable>
  <url type="homepage">https://example.invalid/cablecell</url>
  <developer_name>Cablecell developers</developer_name>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>cable robot</keyword>
    <keyword>CDPR</keyword>
    <keyword>crane</keyword>
  </keywords>
  <provides>
    <binary>cablecell</binary>
    <mediatype>application/x-cablecell+json</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-21"/>
  </releases>
</component>
