<?xml version="1.0" encoding="UTF-8"?>
<!-- The cell file type (docs/packaging.md, "The cell file type"). A cell is JSON, so the type is a
     sub-class of application/json: what opens JSON still opens it. The glob *.cablecell.json is
     longer than *.json and so wins over it. The magic finds a cell without the extension: the
     writer puts "format": "cablecell" first, and the two strings are matched separately within
     the first bytes, so spacing, line breaks and key order do not matter; the quotes keep
     "cablecell-controller-config" and "cablecell-report" out. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-cablecell+json">
    <comment>Cablecell cell description</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.cablecell.json" weight="60"/>
    <magic priority="60">
      <match type="string" offset="0:256" value="&quot;format&quot;">
        <match type="string" offset="0:512" value="&quot;cablecell&quot;"/>
      </match>
    </magic>
    <icon name="cablecell"/>
  </mime-type>
</mime-info>
