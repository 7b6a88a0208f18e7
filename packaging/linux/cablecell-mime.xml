<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-cablecell+json">
    <comment>Cablecell cell description</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.cablecell.json"/>
    <glob pattern="*.cablecell"/>
    <magic priority="60">
      <match type="string" offset="0:64" value="&quot;format&quot;: &quot;cablecell&quot;"/>
    </magic>
    <icon name="cablecell"/>
  </mime-type>
</mime-info>
