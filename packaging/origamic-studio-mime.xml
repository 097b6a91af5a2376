<?xml version="1.0" encoding="UTF-8"?>
<!-- The studio's project files. Installed to share/mime/packages; update-mime-database reads it. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-origamic-project">
    <comment>Origamic Studio project</comment>
    <comment xml:lang="zh_CN">Origamic 纸雕工作室项目</comment>
    <comment xml:lang="zh_TW">Origamic 紙雕工作室專案</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="origamic-studio"/>
    <glob pattern="*.oaproj"/>
    <!-- A project is JSON whose first key names the format; looked for in the first KiB (the JSON writer may put other keys first). -->
    <magic priority="60">
      <match type="string" offset="0:1024" value="&quot;format&quot;: &quot;origamic-project&quot;"/>
      <match type="string" offset="0:1024" value="&quot;format&quot;:&quot;origamic-project&quot;"/>
    </magic>
  </mime-type>
</mime-info>
