<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.origamic.studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>Apache-2.0</project_license>
  <name>Origamic Studio</name>
  <name xml:lang="zh_CN">Origamic 纸雕工作室</name>
  <name xml:lang="zh_TW">Origamic 紙雕工作室</name>
  <summary>Turn a 3D model into a pop-up card</summary>
  <summary xml:lang="zh_CN">把三维模型变成纸雕立体卡片</summary>
  <summary xml:lang="zh_TW">把三維模型變成紙雕立體卡片</summary>
  <description>
    <p>
      Origamic Studio turns a 3D model, an animal above all, into an origamic-architecture pop-up
      card: one sheet, cut and folded, that stands up as a layered relief when opened at 90 degrees.
    </p>
    <p xml:lang="zh_CN">Origamic 纸雕工作室把三维模型（尤其是动物）变成一张纸雕立体卡片：一张纸，剪开并折好，打开到 90 度时立起层层浮雕。</p>
    <p xml:lang="zh_TW">Origamic 紙雕工作室把三維模型（尤其是動物）變成一張紙雕立體卡片：一張紙，剪開並摺好，打開到 90 度時立起層層浮雕。</p>
    <p>
      It cuts the model's silhouette into segments by shading and depth, stacks them as layers between
      the floor and the backdrop, places the connections, and checks that the card is rigid before
      writing a 1:1 printable layout.
    </p>
    <ul>
      <li>Reads OBJ, PLY, STL, OFF and glTF models</li>
      <li>Writes SVG, PDF, DXF and PNG layouts and a JSON report</li>
      <li>English, Simplified and Traditional Chinese</li>
    </ul>
  </description>
  <launchable type="desktop-id">origamic-studio.desktop</launchable>
  <provides>
    <binary>origamic-studio</binary>
    <binary>origamic</binary>
    <mediatype>application/x-origamic-project</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: the command-line tool, the studio and the Debian package.</p>
      </description>
    </release>
  </releases>
</component>
