<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>Arguments</name>
    <message>
        <location filename="../app/cli/Arguments.cpp" line="+15"/>
        <source>unexpected value &quot;%1&quot;</source>
        <translation>不应有的值“%1”</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 needs a value</source>
        <translation>%1 需要一个值</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation>%1：“%2”不是数字</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+11"/>
        <source>%1: %2 is outside [%3, %4]</source>
        <translation>%1：%2 超出范围 [%3, %4]</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>%1: &quot;%2&quot; is not a whole number</source>
        <translation>%1：“%2”不是整数</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: expected three numbers X,Y,Z, got &quot;%2&quot;</source>
        <translation>%1：应为 X,Y,Z 三个数，实际收到“%2”</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: expected UP,FRONT such as +y,+z, got &quot;%2&quot;</source>
        <translation>%1：应为 UP,FRONT 形式（如 +y,+z），实际收到“%2”</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: axes are +x, -x, +y, -y, +z or -z, got &quot;%2&quot;</source>
        <translation>%1：坐标轴须为 +x、-x、+y、-y、+z 或 -z，实际收到“%2”</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the up and front axes must be perpendicular, got &quot;%2&quot;</source>
        <translation>%1：上方轴与正面轴必须互相垂直，实际收到“%2”</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: expected WIDTHxHEIGHT in millimetres such as 150x200, got &quot;%2&quot;</source>
        <translation>%1：应为以毫米为单位的 WIDTHxHEIGHT（如 150x200），实际收到“%2”</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: a point is X,Y in card millimetres, got &quot;%2&quot;</source>
        <translation>%1：点的格式为 X,Y（卡片坐标，单位毫米），实际收到“%2”</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: a merge joins at least two points, &quot;%2&quot; has one</source>
        <translation>%1：每次合并至少需要两个点，“%2”只有一个</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: %2 is a folder, not a file</source>
        <translation>%1：%2 是文件夹，不是文件</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1：文件夹 %2 不存在</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+16"/>
        <source>%1: the folder %2 is not writable</source>
        <translation>%1：文件夹 %2 不可写入</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>%1: %2 is the model itself; writing there would destroy it</source>
        <translation>%1：%2 就是模型文件本身；写入那里会毁掉它</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: %2 is a file, not a folder</source>
        <translation>%1：%2 是文件，不是文件夹</translation>
    </message>
</context>
<context>
    <name>Cli</name>
    <message>
        <location filename="../app/cli/main.cpp" line="+22"/>
        <source>Usage: origamic COMMAND [options]
Turns a 3D model into an origamic-architecture pop-up card.

Commands:
  segment    project a model and cut its silhouette into segments (thesis section 4.1)
  generate   make a rigid, printable pop-up card (SVG, PDF, DXF, PNG, JSON report)

  origamic COMMAND --help    options of a command
  origamic --version         the version
</source>
        <translation>用法：origamic COMMAND [选项]
将 3D 模型转换为纸雕立体卡片。

命令：
  segment    投影模型，并将其剪影分割为区块（学位论文第 4.1 节）
  generate   制作刚性、可打印的纸雕立体卡片（SVG、PDF、DXF、PNG、JSON 报告）

  origamic COMMAND --help    查看命令的选项
  origamic --version         显示版本
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>  suggest    search the light and the placement for the best cards, with a contact sheet
</source>
        <translation>  suggest    搜索光源和摆放方式，找出最好的卡片，并生成缩略图总览
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>  origamic --language L COMMAND ...   messages and PDF texts in L: en, zh_CN or zh_TW
</source>
        <translation>  origamic --language L COMMAND ...   以 L 语言显示信息与 PDF 文字：en、zh_CN 或 zh_TW
</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>origamic: %1
</source>
        <translation>origamic：%1
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>origamic: --language: expected en, zh_CN or zh_TW, got &quot;%1&quot;
</source>
        <translation>origamic：--language：应为 en、zh_CN 或 zh_TW，实际为“%1”
</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>origamic: unknown command &quot;%1&quot;
</source>
        <translation>origamic：未知命令“%1”
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>origamic %1: %2
</source>
        <translation>origamic %1：%2
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Try &apos;origamic %1 --help&apos;.
</source>
        <translation>请运行“origamic %1 --help”查看帮助。
</translation>
    </message>
</context>
<context>
    <name>DocumentCommands</name>
    <message>
        <location filename="../ui/commands/DocumentCommands.cpp" line="+14"/>
        <source>Set %1 to %2</source>
        <translation>将%1设为 %2</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Move the light to (%1, %2, %3)</source>
        <translation>将光源移至 (%1, %2, %3)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Move model %1 to (%2, %3, %4) mm</source>
        <translation>将模型 %1 移至 (%2, %3, %4) mm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Turn model %1 to (%2°, %3°, %4°)</source>
        <translation>将模型 %1 旋转至 (%2°, %3°, %4°)</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>Merge %n segments</source>
        <translation>
            <numerusform>合并 %n 个区块</numerusform>
        </translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Import %1</source>
        <translation>导入 %1</translation>
    </message>
</context>
<context>
    <name>GenerateCommand</name>
    <message>
        <location filename="../app/cli/GenerateCommand.cpp" line="+47"/>
        <location line="+35"/>
        <location line="+10"/>
        <location line="+222"/>
        <source>%1: expected %2, got &quot;%3&quot;</source>
        <translation>%1：应为 %2，实际为“%3”</translation>
    </message>
    <message>
        <location line="-253"/>
        <source>%1 and %2 both name %3: each output needs a file of its own</source>
        <translation>%1 和 %2 都指向 %3：每个输出都需要自己的文件</translation>
    </message>
    <message>
        <location line="+159"/>
        <source>--depth-mode: expected auto, rank, longest-path or measured, got &quot;%1&quot;</source>
        <translation>--depth-mode：应为 auto、rank、longest-path 或 measured，实际收到“%1”</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Usage: origamic generate [MODEL] [options] -o card.svg [--pdf F] [--dxf F] [--png F] [--report F.json]
Makes a rigid 90-degree pop-up card from MODEL (default: the bundled bunny).

</source>
        <translation>用法：origamic generate [MODEL] [选项] -o card.svg [--pdf F] [--dxf F] [--png F] [--report F.json]
由 MODEL（默认：随附的兔子模型）制作刚性的 90 度纸雕立体卡片。

</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Layers and layout (thesis sections 4.2 and 5):
  --depth-mode MODE     rank (thesis eq. 4.4), longest-path (paper eq. 4), measured
                        (the model&apos;s own depth in steps of kappa), or auto: the card is
                        made in rank and in longest-path and the better kept (default auto)
  --kappa K             depth step between layers in mm (kappa, or delta-d) (default 6)
  --epsilon E           largest erosion score of a horizontal connection, eq. 5.5 (default 0.6)
  --min-connection MM   narrowest connection width in mm (default 3)
  --vertical-width MM   width W_C of vertical connections, eq. 5.6 (default 4)
  --nu V                weight of horizontal connection scores, eq. 5.7 (default 1)
Refinement (repairs before merges):
  --max-layers N        at most N layers in the card, for a simpler card (default 0: no limit)
  --min-layer-area MM2  layers smaller than this join a neighbour before layout (default 5)
  --rerank-steps S      re-ranking may reorder layers whose measured depths differ by at most
                        S depth steps (default 1)
  --max-refinements N   repair-or-merge rounds before giving up (default 60)
Output:
  -o, --output FILE     the layout as SVG (mm; cut, mountain, valley and outline layers)
  --pdf FILE            a 1:1 printable PDF with a scale bar and a legend
  --paper SIZE          a4, letter or a5 for the PDF (default a4)
  --dxf FILE            DXF for cutting machines (layers CUT, MOUNTAIN, VALLEY, OUTLINE)
  --png FILE            a preview picture
  --report FILE         a JSON report of layers, connections, stability and timings
Exit status: 0 a rigid card was written, 1 bad input file, 2 bad arguments,
3 no rigid card could be made (nothing but the report is written).
</source>
        <translation>图层与展开图（学位论文第 4.2 节与第 5 节）：
  --depth-mode MODE     rank（学位论文的式 4.4）、longest-path（论文的式 4）、measured
                        （按模型自身的深度，以 kappa 为步长），或 auto：分别用 rank 与
                        longest-path 生成卡片，保留较好的一张（默认 auto）
  --kappa K             相邻图层之间的深度间距，单位 mm（kappa，即 delta-d）（默认 6）
  --epsilon E           水平连接的最大侵蚀分数，式 5.5（默认 0.6）
  --min-connection MM   连接的最小宽度，单位 mm（默认 3）
  --vertical-width MM   垂直连接的宽度 W_C，式 5.6（默认 4）
  --nu V                水平连接分数的权重，式 5.7（默认 1）
细化（先修补，后合并）：
  --max-layers N        卡片中最多 N 个图层，用于较简单的卡片（默认 0：不限）
  --min-layer-area MM2  小于此面积的图层在生成展开图前并入相邻图层（默认 5）
  --rerank-steps S      深度等级调整只可交换实测深度之差不超过 S 个深度间距的图层
                        （默认 1）
  --max-refinements N   放弃之前的修补或合并轮数（默认 60）
输出：
  -o, --output FILE     SVG 格式的展开图（单位 mm；含切割线、山折线、谷折线与轮廓线图层）
  --pdf FILE            1:1 可打印的 PDF，附比例尺与图例
  --paper SIZE          PDF 的纸张尺寸：a4、letter 或 a5（默认 a4）
  --dxf FILE            供切割机使用的 DXF（图层 CUT、MOUNTAIN、VALLEY、OUTLINE）
  --png FILE            预览图
  --report FILE         JSON 报告，包含图层、连接、稳定性与耗时
退出状态：0 已写出刚性卡片，1 输入文件有误，2 参数有误，
3 无法制作刚性卡片（只写出报告）。
</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>no output file given (-o card.svg)</source>
        <translation>未指定输出文件（-o card.svg）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no MODEL given: using the bundled Stanford bunny (%1)
</source>
        <translation>未指定 MODEL：使用随附的斯坦福兔子模型（%1）
</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>note: %1
</source>
        <translation>提示：%1
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>warning: merge %1: %2
</source>
        <translation>警告：第 %1 组合并：%2
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>refinement: %1
</source>
        <translation>细化：%1
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stage %1: %2 ms
</source>
        <translation>阶段 %1：%2 ms
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>segments: %1, layers at first: %2, layers in the card: %3, connections: %4
</source>
        <translation>区块：%1，初始图层：%2，卡片中的图层：%3，连接：%4
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>layer %1: %2, %3, paper rule %4: %5
</source>
        <translation>图层 %1：%2，%3，论文规则 %4：%5
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>not assessed</source>
        <translation>未评估</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>silhouette IoU %1, depth agreement %2
</source>
        <translation>剪影 IoU %1，深度一致度 %2
</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>rigid</source>
        <translation>刚性</translation>
    </message>
    <message>
        <location line="-281"/>
        <source>%1: &quot;%2&quot; is not a way to hold a layer (shelf, strip, rank, merge or auto)</source>
        <translation>%1：“%2”不是支撑图层的方式（shelf、strip、rank、merge 或 auto）</translation>
    </message>
    <message>
        <location line="+110"/>
        <source>%1: cannot read %2</source>
        <translation>%1：无法读取 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: %2 is not a suggestion written by origamic suggest</source>
        <translation>%1：%2 不是 origamic suggest 写出的建议</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>Layer edits (card points in mm: x right of the centre line, y above the ground;
repeatable, applied in the order given, before the refinement):
  --move-layer X,Y:RANK       move the layer under X,Y to depth rank RANK (0 = frontmost)
  --delete-layer X,Y          delete the layer under X,Y; its pixels join the neighbour
                              sharing the longest border
  --remove-layer X,Y          delete the layer under X,Y and cut its pixels off the card
  --merge-layers X1,Y1:X2,Y2  merge the layer under X1,Y1 into the one under X2,Y2
  --hold-layer X,Y:KIND[:ARG] choose what holds the layer under X,Y: shelf:X2,Y2 (it stands on
                              the shelf of the layer under X2,Y2), strip[:X] (a support strip
                              down to the ground at card x X, default its own x), rank:R,
                              merge:X2,Y2, or auto (leave it to the program again)
</source>
        <translation>图层编辑（卡片上的点，单位 mm：x 为中线右侧距离，y 为地板以上高度；
可重复，按给出的顺序在细化之前应用）：
  --move-layer X,Y:RANK       把 X,Y 处的图层移到深度等级 RANK（0 = 最前）
  --delete-layer X,Y          删除 X,Y 处的图层；其像素并入共同边界最长的相邻图层
  --remove-layer X,Y          删除 X,Y 处的图层，并把其像素从卡片上剪去
  --merge-layers X1,Y1:X2,Y2  把 X1,Y1 处的图层合并到 X2,Y2 处的图层
  --hold-layer X,Y:KIND[:ARG] 选择支撑 X,Y 处图层的方式：shelf:X2,Y2（立于 X2,Y2 处图层的台阶上），
                              strip[:X]（在卡片 x = X 处向下到地板的支撑条，默认取其自身的 x），
                              rank:R、merge:X2,Y2，或 auto（重新交给程序决定）
</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Suggestions (origamic suggest):
  --from-suggestion DIR       remake the card of DIR (DIR/N written by origamic suggest) from its
                              suggestion.json; options after it override its parameters
</source>
        <translation>建议（origamic suggest）：
  --from-suggestion DIR       按 DIR（origamic suggest 写出的 DIR/N）中的 suggestion.json
                              重新生成其卡片；其后的选项覆盖其参数
</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>read %1: %2, %3 (%4 degenerate skipped) in %5 ms
</source>
        <translation>已读取 %1：%2，%3（跳过 %4 个退化三角形），耗时 %5 ms
</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n vert(ex|ices)</source>
        <translation>
            <numerusform>%n 个顶点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n triangle(s)</source>
        <translation>
            <numerusform>%n 个三角形</numerusform>
        </translation>
    </message>
    <message>
        <location line="+22"/>
        <source>moves</source>
        <translation>可活动</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>error: could not make a rigid card: %1
</source>
        <translation>错误：无法制作刚性卡片：%1
</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+9"/>
        <location line="+3"/>
        <location line="+4"/>
        <location line="+4"/>
        <location line="+7"/>
        <source>wrote %1
</source>
        <translation>已写入 %1
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the card is rigid
</source>
        <translation>卡片为刚性
</translation>
    </message>
</context>
<context>
    <name>Holds</name>
    <message>
        <location filename="../ui/locale/HoldTexts.cpp" line="+17"/>
        <source>stands on the ground</source>
        <translation>立于地板上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stands on the ground by a strip of its own</source>
        <translation>以自身的支撑条立于地板上</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stands on the ground by a support strip hiding %1 mm² of a deeper layer</source>
        <translation>以支撑条立于地板上，遮住较深图层 %1 mm²</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>stands on the shelf of layer %1</source>
        <translation>立于图层 %1 的台阶上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stands on the shelf of layer %1, which has no shoulder</source>
        <translation>立于图层 %1 的台阶上，该台阶没有延伸到背板的肩部</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held by its connections to rigid patches</source>
        <translation>由连接到刚性面片的连接固定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing holds it</source>
        <translation>没有任何结构支撑它</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>has no patch on the sheet: layers in front took all of its area</source>
        <translation>在纸张上没有面片：前方的图层占去了它的全部面积</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, re-ranked from %1 to %2 (depth error %3 mm)</source>
        <translation>，深度等级由 %1 调整为 %2（深度误差 %3 mm）</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <location filename="../ui/locale/Language.cpp" line="+64"/>
        <source>ORIGAMIC_TRANSLATION_FILE: cannot load &quot;%1&quot;</source>
        <translation>ORIGAMIC_TRANSLATION_FILE：无法加载“%1”</translation>
    </message>
</context>
<context>
    <name>Parameters</name>
    <message>
        <location filename="../ui/document/Parameters.cpp" line="+10"/>
        <source>Rank</source>
        <translation>排序</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longest path</source>
        <translation>最长路径</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured depth</source>
        <translation>实测深度</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+4"/>
        <location line="+5"/>
        <source>Card</source>
        <translation>卡片</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Sheet width</source>
        <translation>纸张宽度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of the flat sheet; the backdrop and the ground share it.</source>
        <translation>展平纸张的宽度；背板与地板宽度相同。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sheet height</source>
        <translation>纸张高度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height of the flat sheet, both halves: the upper half becomes the backdrop, the lower the ground.</source>
        <translation>展平纸张的总高度（两半合计）：上半部成为背板，下半部成为地板。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Resolution</source>
        <translation>栅格分辨率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Raster pixels per millimetre for every stage. Higher is finer and slower.</source>
        <translation>各阶段每毫米的栅格像素数。数值越高越精细，也越慢。</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+3"/>
        <location line="+4"/>
        <location line="+4"/>
        <location line="+4"/>
        <location line="+4"/>
        <location line="+4"/>
        <source>Shape</source>
        <translation>形状</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Shading threshold k</source>
        <translation>着色阈值 k</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 4.1: a pixel is lit when n·l ≥ k. Lower k lights more of the model.</source>
        <translation>式 4.1：当 n·l ≥ k 时像素受光。k 越低，模型受光的部分越多。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Depth offset α</source>
        <translation>深度偏移 α</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 4.2: depth is remapped to clamp(β(α − C_d), 0, 1); α shifts the range.</source>
        <translation>式 4.2：深度重映射为 clamp(β(α − C_d), 0, 1)；α 平移其范围。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Depth gain β</source>
        <translation>深度增益 β</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 4.2: β stretches depth differences before edge detection.</source>
        <translation>式 4.2：β 在边缘检测前放大深度差异。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Canny high threshold</source>
        <translation>Canny 高阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges start where a step exceeds this share of the full range.</source>
        <translation>变化幅度超过全范围的此比例时，开始一条边缘。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Canny low threshold</source>
        <translation>Canny 低阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges continue while a step exceeds this share; at most the high threshold.</source>
        <translation>变化幅度超过此比例时，边缘继续延伸；不得大于高阈值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Erosion</source>
        <translation>侵蚀</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pieces that vanish under an erosion of this radius are dropped, then the rest grow back.</source>
        <translation>以此半径侵蚀后消失的碎片会被舍弃，其余碎片随后恢复原状。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Depth bands</source>
        <translation>深度分带</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segments deeper than this are cut along lines of equal depth this far apart, so a smooth body no edge closes becomes layers; 0 keeps the thesis&apos; segments. Automatic makes the card of the thesis&apos; segments and of 6, 4, 2 and 1 mm bands and keeps the one with the most layers.</source>
        <translation>深度跨度超过此值的区块沿相隔此距离的等深线切开，使没有边缘围住的光滑形体也能分成图层；0 保留学位论文的区块。“自动”分别用学位论文的区块和 6、4、2、1 mm 的深度带做卡片，保留图层最多的一张。</translation>
    </message>
    <message>
        <location line="-46"/>
        <location line="+54"/>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+13"/>
        <source>Layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Depth quantization</source>
        <translation>深度量化</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rank: D&apos; = D_L0 + κ·i (thesis eq. 4.4). Longest path: D = D_G + kΔd along the layer graph (paper eq. 4). Measured depth: the model&apos;s own depth in steps of κ, neighbours in one step joined. Automatic makes the card with rank and with longest path and keeps the better one.</source>
        <translation>排序：D&apos; = D_L0 + κ·i（学位论文的式 4.4）。最长路径：沿图层图计算 D = D_G + kΔd（论文的式 4）。实测深度：按模型自身的深度以 κ 为步长，同一步长内的相邻图层合并。自动：分别用排序与最长路径生成卡片，保留较好的一张。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Depth step κ / Δd</source>
        <translation>深度间距 κ / Δd</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between neighbouring depth ranks; shrunk when the ground is too short.</source>
        <translation>相邻深度等级之间的距离；地板太短时会自动缩小。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+4"/>
        <location line="+3"/>
        <location line="+3"/>
        <location line="+3"/>
        <location line="+5"/>
        <location line="+5"/>
        <location line="+5"/>
        <source>Connections</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>δ11</source>
        <translation>δ11</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.1: S_H = (1/|slope| + δ11)·δ12; keeps flat contours from scoring infinitely.</source>
        <translation>式 5.1：S_H = (1/|slope| + δ11)·δ12；避免平坦轮廓线的分数变为无穷大。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>δ12</source>
        <translation>δ12</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.1: weight of the horizontal score S_H.</source>
        <translation>式 5.1：水平分数 S_H 的权重。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>δ21</source>
        <translation>δ21</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.2: S_V = (|slope| + δ21)·δ22; lets vertical contours score.</source>
        <translation>式 5.2：S_V = (|slope| + δ21)·δ22；使垂直轮廓线也能得分。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>δ22</source>
        <translation>δ22</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.2: weight of the vertical score S_V.</source>
        <translation>式 5.2：垂直分数 S_V 的权重。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Erosion limit ε</source>
        <translation>侵蚀上限 ε</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.5: a horizontal connection may eat at most ε pixels of its source layer per base pixel.</source>
        <translation>式 5.5：每个底边像素，水平连接最多可侵蚀其来源图层 ε 个像素。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Minimum connection width</source>
        <translation>连接的最小宽度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>§5.4: narrower connections tear; they are not placed.</source>
        <translation>§5.4：更窄的连接会撕裂，因此不予放置。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Vertical connection width W_C</source>
        <translation>垂直连接宽度 W_C</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>§5.3, eq. 5.6: width of a vertical connection&apos;s connecting part.</source>
        <translation>§5.3，式 5.6：垂直连接中连接部分的宽度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Score weight ν</source>
        <translation>分数权重 ν</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.7: weighs horizontal against vertical connection scores.</source>
        <translation>式 5.7：水平连接分数相对于垂直连接分数的权重。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+5"/>
        <location line="+5"/>
        <location line="+5"/>
        <source>Stability</source>
        <translation>稳定性</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Minimum layer area</source>
        <translation>最小图层面积</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layers smaller than this are unprintable slivers: the neighbour sharing the longest border takes them in before layout.</source>
        <translation>小于此面积的图层是无法打印的碎片：在生成展开图之前，并入共同边界最长的相邻图层。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Re-ranking reach (steps of κ)</source>
        <translation>深度等级调整范围（κ 的倍数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A layer may be moved behind the layer it rests on, to stand on its shelf, only when their measured depths differ by at most this many depth steps.</source>
        <translation>只有当两者实测深度之差不超过此数目的深度间距时，图层才可以移到其所依托图层的后方，立于其台阶上。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Most layers</source>
        <translation>最多图层数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At most this many layers in the card, for a simpler first card; 0 means no limit.</source>
        <translation>卡片中最多的图层数，用于制作较简单的第一张卡片；0 表示不限。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Refinement rounds</source>
        <translation>细化轮数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many repair-or-merge rounds may run before the studio reports that the card cannot be made rigid.</source>
        <translation>在工作室报告无法使卡片成为刚性之前，最多可执行的修补或合并轮数。</translation>
    </message>
</context>
<context>
    <name>PrintedCard</name>
    <message>
        <location filename="../ui/locale/PrintTexts.cpp" line="+16"/>
        <source>Origamic architecture card</source>
        <translation>纸雕立体卡片</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cut</source>
        <translation>切割线</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mountain fold</source>
        <translation>山折线</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Valley fold</source>
        <translation>谷折线</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sheet border</source>
        <translation>纸张边界</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>50 mm</source>
        <extracomment>The label of the PDF&apos;s 50 mm scale bar.</extracomment>
        <translation>50 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cut the solid lines, score and fold the dashed lines, open to 90°.</source>
        <translation>沿实线切割，沿虚线压痕并折叠，打开到 90°。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How to make the card</source>
        <translation>卡片制作步骤</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open at 90°</source>
        <extracomment>Caption of the assembly page&apos;s picture of the card opened to a right angle.</extracomment>
        <translation>打开至 90°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Half open (45°)</source>
        <translation>半开（45°）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cut the solid black lines with a craft knife on a cutting mat; do not cut the dashed lines.</source>
        <translation>在切割垫上用美工刀沿黑色实线切割；虚线不要切。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Score every dashed line along a ruler with a blunt point (an empty ballpoint pen).</source>
        <translation>用钝头（没有墨水的圆珠笔）沿直尺在每条虚线上压痕。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fold the valley folds (blue, dashed) towards you.</source>
        <translation>将谷折线（蓝色虚线）向自己一侧折。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fold the mountain folds (red, dash-dot) away from you.</source>
        <translation>将山折线（红色点划线）向远离自己的一侧折。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open the card to 90° and press each layer into place; close it flat to keep it.</source>
        <translation>将卡片打开至 90°，把每个图层按到位；保存时合平。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sheet %1 × %2; folded card %1 × %3.</source>
        <extracomment>%1 and %2 are the flat sheet&apos;s width and height, %3 the folded card&apos;s height, each with its unit (&quot;150 mm&quot;).</extracomment>
        <translation>纸张 %1 × %2；对折后的卡片 %1 × %3。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper: card stock of 160–220 g/m² (about 60–80 lb cover). Thinner paper sags, thicker paper cracks along the folds.</source>
        <translation>纸张：160–220 g/m² 的卡纸（约 60–80 lb cover）。更薄的纸会下垂，更厚的纸会沿折线开裂。</translation>
    </message>
</context>
<context>
    <name>SegmentCommand</name>
    <message>
        <location filename="../app/cli/SegmentCommand.cpp" line="+32"/>
        <source>--light: the direction must not be zero</source>
        <translation>--light：方向不能为零向量</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>Usage: origamic segment [MODEL] [options] -o segments.png [--debug-dir DIR]
Projects MODEL (default: the bundled bunny) onto the card, cuts its silhouette into segments and writes them as an image.

</source>
        <translation>用法：origamic segment [MODEL] [选项] -o segments.png [--debug-dir DIR]
将 MODEL（默认：随附的兔子模型）投影到卡片上，把其剪影分割为区块，并输出为图像。

</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Output:
  -o, --output FILE     the segment image (PNG)
  --debug-dir DIR       also write every stage&apos;s image into DIR
</source>
        <translation>输出：
  -o, --output FILE     区块图像（PNG）
  --debug-dir DIR       同时将各阶段的图像写入 DIR
</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+2"/>
        <location line="+7"/>
        <source>error: %1
</source>
        <translation>错误：%1
</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>unknown option %1</source>
        <translation>未知选项 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>only one MODEL may be given, &quot;%1&quot; is a second</source>
        <translation>只能指定一个 MODEL，“%1”是第二个</translation>
    </message>
    <message>
        <location line="+103"/>
        <source>no MODEL given: using the bundled Stanford bunny (%1)
</source>
        <translation>未指定 MODEL：使用随附的斯坦福兔子模型（%1）
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no output file given (-o segments.png)</source>
        <translation>未指定输出文件（-o segments.png）</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>--canny-low (%1) must not exceed --canny-high (%2)</source>
        <translation>--canny-low（%1）不得大于 --canny-high（%2）</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>%1: &quot;%2&quot; is neither auto nor a depth in mm</source>
        <translation>%1：“%2”既不是 auto，也不是以毫米为单位的深度</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Model placement:
  --orient UP,FRONT     signed model axes: UP becomes card up, FRONT faces the viewer (default +y,+z)
  --rotate X,Y,Z        extra rotations in degrees about card x, y, z (default 0,0,0)
  --scale S             millimetres per model unit (default: fit the card)
Card:
  --card WxH|NAME       flat sheet size in millimetres, or postcard (100x148), a6 (105x148)
                        or a5 (148x210) (default 150x200)
  --px-per-mm N         raster resolution (default 5)
Shape stage (thesis section 4.1):
  --light X,Y,Z         direction towards the light in card space (default -0.45,0.75,0.5)
  --k K                 bi-level shading threshold, n.l &gt;= k is lit, 0..1 (default 0.5)
  --alpha A --beta B    depth remap C&apos;d = clamp(B(A - Cd), 0, 1) (default 1, 1)
  --canny-high H        Canny high threshold, 0..1 (default 0.25)
  --canny-low L         Canny low threshold, 0..H (default 0.1)
  --erode PX            drop pieces thinner than this radius in pixels (default 3)
  --depth-band MM|auto  cut segments deeper than MM along iso-depth lines MM apart;
                        0 keeps the thesis&apos; segments; auto (the default) makes the card
                        of the thesis&apos; segments and of 6, 4, 2 and 1 mm bands, keeps the
                        best (segment shows auto as the thesis&apos; segments)
  --merge &quot;X,Y+X,Y&quot;     merge the segments under these card points (mm); repeat or
                        separate groups with &apos;;&apos;
</source>
        <translation>模型摆放：
  --orient UP,FRONT     带正负号的模型轴：UP 成为卡片的上方，FRONT 朝向观看者（默认 +y,+z）
  --rotate X,Y,Z        绕卡片 x、y、z 轴的额外旋转，单位为度（默认 0,0,0）
  --scale S             每个模型单位对应的毫米数（默认：适应卡片大小）
卡片：
  --card WxH|NAME       展平纸张的尺寸，单位毫米，或 postcard（100x148）、a6（105x148）
                        或 a5（148x210）（默认 150x200）
  --px-per-mm N         栅格分辨率（默认 5）
形状阶段（学位论文第 4.1 节）：
  --light X,Y,Z         卡片空间中指向光源的方向（默认 -0.45,0.75,0.5）
  --k K                 双阶着色阈值，n.l &gt;= k 视为受光，0..1（默认 0.5）
  --alpha A --beta B    深度重映射 C&apos;d = clamp(B(A - Cd), 0, 1)（默认 1, 1）
  --canny-high H        Canny 高阈值，0..1（默认 0.25）
  --canny-low L         Canny 低阈值，0..H（默认 0.1）
  --erode PX            去除比此半径（像素）更细的碎片（默认 3）
  --depth-band MM|auto  把深度跨度超过 MM 的区块沿相隔 MM 的等深线切开；
                        0 保留学位论文的区块；auto（默认）分别用学位论文的区块
                        和 6、4、2、1 mm 的深度带做卡片，保留最好的一张
                        （segment 把 auto 显示为学位论文的区块）
  --merge &quot;X,Y+X,Y&quot;     合并这些卡片坐标点（mm）所在的区块；可重复指定，
                        或用 &apos;;&apos; 分隔多组
</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>error: not enough memory to make this card: use a simplified model, a lower --px-per-mm or a smaller card
</source>
        <translation>错误：内存不足，无法制作这张卡片：请使用简化的模型、较低的 --px-per-mm 或较小的卡片
</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>read %1: %2, %3 (%4, %5 degenerate skipped) in %6 ms
</source>
        <translation>已读取 %1：%2，%3（%4，跳过 %5 个退化三角形），耗时 %6 ms
</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n vert(ex|ices)</source>
        <translation>
            <numerusform>%n 个顶点</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n triangle(s)</source>
        <translation>
            <numerusform>%n 个三角形</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n polygon(s) triangulated</source>
        <translation>
            <numerusform>三角化 %n 个多边形</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>projected to %1 x %2 px (%3 px/mm), silhouette %4 px, in %5 ms
</source>
        <translation>已投影为 %1 x %2 px（%3 px/mm），剪影 %4 px，耗时 %5 ms
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>error: the model is not visible on the card; check --orient, --rotate and --scale
</source>
        <translation>错误：模型在卡片上不可见；请检查 --orient、--rotate 和 --scale
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>stage %1: %2 ms
</source>
        <translation>阶段 %1：%2 ms
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>warning: merge %1: %2
</source>
        <translation>警告：第 %1 组合并：%2
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pieces: %1, survived erosion: %2, segments: %3
</source>
        <translation>碎片：%1，侵蚀后保留：%2，区块：%3
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>error: could not write %1
</source>
        <translation>错误：无法写入 %1
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>wrote %1
</source>
        <translation>已写入 %1
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>wrote the stage images to %1
</source>
        <translation>已将各阶段的图像写入 %1
</translation>
    </message>
</context>
<context>
    <name>StudioMain</name>
    <message>
        <location filename="../app/studio/main.cpp" line="+46"/>
        <source>Turns a 3D model into an origamic-architecture pop-up card.</source>
        <translation>将 3D 模型制作成纸雕立体卡片。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A model (OBJ, PLY, STL, OFF, glTF) or an .oaproj project.</source>
        <translation>模型文件（OBJ、PLY、STL、OFF、glTF）或 .oaproj 项目。</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Open the file, wait until the card is made, save a picture of the window to FILE and quit.</source>
        <translation>打开文件，等待卡片生成完毕，将窗口截图保存到 FILE，然后退出。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use language L for this session: en, zh_CN or zh_TW.</source>
        <translation>本次运行使用 L 语言：en、zh_CN 或 zh_TW。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>origamic-studio: --language: expected en, zh_CN or zh_TW, got &quot;%1&quot;</source>
        <translation>origamic-studio：--language：应为 en、zh_CN 或 zh_TW，实际为“%1”</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>origamic-studio: %1: %2</source>
        <translation>origamic-studio：%1：%2</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Recover unsaved work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Origamic Studio did not close properly last time. Restore the work it saved automatically?</source>
        <translation>Origamic Studio 上次未正常关闭。要恢复自动保存的工作吗？</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>origamic-studio: cannot write %1</source>
        <translation>origamic-studio：无法写入 %1</translation>
    </message>
</context>
<context>
    <name>SuggestCommand</name>
    <message>
        <location filename="../app/cli/SuggestCommand.cpp" line="+53"/>
        <source>Usage: origamic suggest [MODEL] [options] -o DIR
Searches the light, the shading threshold k, a turn of the model about the vertical axis, the depth
mode and kappa for the best rigid cards of MODEL (default: the bundled bunny), and writes DIR/1..N
(card.svg, card.png, report.json, suggestion.json) and DIR/contact-sheet.png.

</source>
        <translation>用法：origamic suggest [MODEL] [选项] -o DIR
在光源、明暗阈值 k、模型绕竖直轴的转动、深度模式和 kappa 中搜索 MODEL（默认：随附的兔子）
最好的刚性卡片，并写出 DIR/1..N（card.svg、card.png、report.json、suggestion.json）
和 DIR/contact-sheet.png。

</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Layers and layout: the options of origamic generate (--depth-mode, --kappa, --epsilon, ...) set the
parameters the search starts from and keeps.
Search:
  -n N                  suggestions to write (default 6)
  --candidates N        candidates of the coarse pass; the first is the given parameters (default 48)
  --full N              best candidates rerun at full resolution (default: the larger of 6 and N)
  --coarse S            the coarse pass runs at S times --px-per-mm (default 0.5)
  --max-turn DEG        turns of the model up to DEG degrees either way, 0..30 (default 30)
  --min-distance DEG    suggestions at least this far apart: light angle + turn difference +
                        50 per unit of k + 10 for another depth mode + 2 per mm of kappa (default 20)
  --threads N           worker threads (default: one per core)
  -o, --output DIR      the directory to write
Exit status: 0 suggestions written, 1 bad input file, 2 bad arguments, 3 no rigid card found.
</source>
        <translation>图层与布局：origamic generate 的选项（--depth-mode、--kappa、--epsilon……）设定搜索的起点
及保持不变的参数。
搜索：
  -n N                  写出的建议数（默认 6）
  --candidates N        粗搜索的候选数；第一个是给定的参数（默认 48）
  --full N              以完整分辨率重算的最佳候选数（默认：6 和 N 中较大者）
  --coarse S            粗搜索以 --px-per-mm 的 S 倍运行（默认 0.5）
  --max-turn DEG        模型向两侧最多转动 DEG 度，0..30（默认 30）
  --min-distance DEG    建议之间至少相距：光源夹角 + 转动之差 + 每单位 k 计 50
                        + 不同深度模式计 10 + 每毫米 kappa 计 2（默认 20）
  --threads N           工作线程数（默认：每个核心一个）
  -o, --output DIR      要写入的目录
退出状态：0 已写出建议，1 输入文件有误，2 参数有误，3 找不到刚性卡片。
</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>--merge: not with suggest, the segments change with every light</source>
        <translation>--merge：不能与 suggest 一起使用，区块随每个光源而变</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no output directory given (-o DIR)</source>
        <translation>未给出输出目录（-o DIR）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>--full (%1) must not exceed --candidates (%2)</source>
        <translation>--full（%1）不得超过 --candidates（%2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>-n (%1) must not exceed --full (%2)</source>
        <translation>-n（%1）不得超过 --full（%2）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no MODEL given: using the bundled Stanford bunny (%1)
</source>
        <translation>未指定 MODEL：使用随附的斯坦福兔子模型（%1）
</translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>error: none of the %n candidate(s) made a rigid card</source>
        <translation>
            <numerusform>错误：%n 个候选都没有做出刚性卡片</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 candidates, %2 at full resolution, in %3 s
</source>
        <translation>%1 个候选，其中 %2 个以完整分辨率计算，用时 %3 s
</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>score = L + 0.5*D + 2*rho + 2*IoU + 0.5*min(w, 3 mm)/3 mm - 0.25*C/m: L layers of at least 1 % of the card, D their distinct distances, rho depth agreement, IoU silhouette IoU, w narrowest connection, C cut length; rigid cards only
</source>
        <translation>分数 = L + 0.5*D + 2*rho + 2*IoU + 0.5*min(w, 3 mm)/3 mm - 0.25*C/m：L 为占卡片至少 1 % 的图层数，D 为其不同距离数，rho 为深度一致度，IoU 为剪影 IoU，w 为最窄的连接，C 为切割线长度；只计刚性卡片
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rank  score  layers  distances  agreement  IoU    light               k     turn  depth mode    kappa
</source>
        <translation>名次  分数   图层    距离       一致度     IoU    光源                k     转动  深度模式      kappa
</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>error: could not write %1
</source>
        <translation>错误：无法写入 %1
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>      generate options: %1
</source>
        <translation>      generate 选项：%1
</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%1. score %2: %n layer(s)</source>
        <translation>
            <numerusform>%1. 分数 %2：%n 个图层</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>light %1, k %2, turn %3°</source>
        <translation>光源 %1，k %2，转动 %3°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, kappa %2 mm, agreement %3, IoU %4</source>
        <translation>%1，kappa %2 mm，一致度 %3，IoU %4</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>layers against your own parameters, each as one cut of the segments in the coarse pass (generate tries several cuts and may keep more):
</source>
        <translation>与你自己的参数比较图层数，双方均为粗略阶段中对区块的一次切分（generate 会尝试多种切分，可能保留更多图层）：
</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>  the best candidate keeps %n layer(s), %1 more than your parameters (%2)
</source>
        <translation>
            <numerusform>  最佳候选保留 %n 个图层，比你的参数（%2）多 %1 个
</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>  none keeps %1 more than your parameters (%2): %n candidate(s) had %3 or more layers at first, but the refinement merged layers to make each card rigid (at most %4 kept)
</source>
        <translation>
            <numerusform>  没有候选比你的参数（%2）多 %1 个图层：%n 个候选起初有 %3 个或更多图层，但细化为使每张卡片刚性而合并了图层（最多保留 %4 个）
</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>  none keeps %1 more than your parameters (%2): no candidate&apos;s segments give more than %3 layers at first (of at least 1 % of the card), so no refinement could keep more
</source>
        <translation>  没有候选比你的参数（%2）多 %1 个图层：没有候选的区块起初给出超过 %3 个图层（每个至少占卡片的 1 %），因此任何细化都无法保留更多
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>wrote %1 and %2
</source>
        <translation>已写出 %1 和 %2
</translation>
    </message>
</context>
<context>
    <name>origamic::ui</name>
    <message>
        <location filename="../ui/commands/GraphEditCommand.cpp" line="+14"/>
        <source>(%1, %2) mm</source>
        <translation>(%1, %2) mm</translation>
    </message>
</context>
<context>
    <name>origamic::ui::GraphEditCommand</name>
    <message>
        <location line="+13"/>
        <source>Move layer at %1 to rank %2</source>
        <translation>将位于 %1 的图层移至等级 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove layer at %1 from the card</source>
        <translation>从卡片中移除位于 %1 的图层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete layer at %1 into its neighbour</source>
        <translation>删除位于 %1 的图层（并入相邻图层）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge layer at %1 into layer at %2</source>
        <translation>将位于 %1 的图层合并到位于 %2 的图层</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand layer at %1 on the shelf of layer at %2</source>
        <translation>让 %1 处的图层立于 %2 处图层的台阶上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a support strip to layer at %1</source>
        <translation>为 %1 处的图层添加支撑条</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Leave holding layer at %1 to the program</source>
        <translation>把 %1 处图层的支撑交给程序决定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edit the layer graph</source>
        <translation>编辑图层图</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LayerGraphModel</name>
    <message>
        <location filename="../ui/graph/LayerGraphModel.cpp" line="+128"/>
        <source>stands on the ground</source>
        <translation>立于地板上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on a strip to the ground</source>
        <translation>立于通向地板的支撑条上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on a support strip hiding %1 mm²</source>
        <translation>立于支撑条上，遮住 %1 mm²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on layer %1&apos;s shelf</source>
        <translation>立于图层 %1 的台阶上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>held by its connections</source>
        <translation>由其连接固定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing holds it</source>
        <translation>没有任何结构支撑它</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hidden by the layers in front</source>
        <translation>被前方的图层遮住</translation>
    </message>
    <message>
        <location line="+147"/>
        <source>node %1</source>
        <translation>节点 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the ground</source>
        <translation>地板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the backdrop</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>layer %1</source>
        <translation>图层 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+75"/>
        <location line="+40"/>
        <source>There is no node %1 in the layer graph.</source>
        <translation>图层图中没有节点 %1。</translation>
    </message>
    <message>
        <location line="-111"/>
        <source>%1 keeps its place: only layers move to another depth.</source>
        <translation>%1的位置固定不变：只有图层可以移到其他深度。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rank %1 is outside 0..%2: %3 cannot go in front of the front rank or behind the deepest one.</source>
        <translation>等级 %1 超出 0..%2 的范围：%3不能移到最前面的等级之前，也不能移到最深的等级之后。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 already stands at rank %2.</source>
        <translation>%1已位于等级 %2。</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+21"/>
        <source>%1 would share rank %2 with its neighbour %3: two neighbouring layers at one depth would be one flat sheet.</source>
        <translation>%1将与相邻的%3同处等级 %2：同一深度上的两个相邻图层会连成一整片平面。</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>%1 must stay behind %2 (rank %3), the shallower neighbour that holds it: rank %4 would invert the graph&apos;s order.</source>
        <translation>%1必须留在支撑它的较浅相邻图层%2（等级 %3）之后：移到等级 %4 会颠倒图层图的顺序。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 must stay in front of %2 (rank %3), the deeper neighbour it holds: rank %4 would invert the graph&apos;s order.</source>
        <translation>%1必须留在由它支撑的较深相邻图层%2（等级 %3）之前：移到等级 %4 会颠倒图层图的顺序。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>The ground cannot be deleted: it is the lower half of the card that every layer stands on.</source>
        <translation>地板不能删除：它是卡片的下半部，所有图层都立于其上。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The backdrop cannot be deleted: it is the upper half of the card that holds the layers from behind.</source>
        <translation>背板不能删除：它是卡片的上半部，从后方支撑着各个图层。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is the only layer: removing it would leave an empty card.</source>
        <translation>%1是唯一的图层：移除它会留下一张空白卡片。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 touches no other layer, so there is nothing to join; remove it from the card instead.</source>
        <translation>%1没有接触任何其他图层，因此无处可并入；请改为将它从卡片中移除。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 cannot be merged: only layers merge.</source>
        <translation>%1不能合并：只有图层可以合并。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Pick two different layers to merge.</source>
        <translation>请选择两个不同的图层进行合并。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 and %2 are not neighbours: only layers that share a border can become one.</source>
        <translation>%1与%2不相邻：只有具有共同边界的图层才能合为一体。</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>There is no layer %1 in the layer graph.</source>
        <translation>图层图中没有图层 %1。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 does not rest on %2: a layer can only stand on the shelf of a layer under its bottom edge.</source>
        <translation>%1 并不依托于 %2：图层只能立于其底边下方图层的台阶上。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 already stands on the ground: it needs no strip.</source>
        <translation>%1 已立于地板上，不需要支撑条。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The program already chooses what holds %1.</source>
        <translation>%1 的支撑已由程序决定。</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LayerGraphView</name>
    <message>
        <location filename="../ui/views/LayerGraphView.cpp" line="+78"/>
        <source>rule 1 · ground and backdrop</source>
        <translation>规则 1 · 地板与背板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 2 · ground or backdrop + stable</source>
        <translation>规则 2 · 地板或背板 + 稳定图层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 3 · two stable layers</source>
        <translation>规则 3 · 两个稳定图层</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no paper rule</source>
        <translation>无适用的论文规则</translation>
    </message>
    <message>
        <location line="+115"/>
        <source>Layer %1</source>
        <translation>图层 %1</translation>
    </message>
    <message>
        <location line="-48"/>
        <location line="+49"/>
        <location line="+804"/>
        <source>Ground</source>
        <translation>地板</translation>
    </message>
    <message>
        <location line="-852"/>
        <location line="+49"/>
        <location line="+803"/>
        <source>Backdrop</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="-798"/>
        <location line="+798"/>
        <source>r%1</source>
        <translation>%1级</translation>
    </message>
    <message numerus="yes">
        <location line="-787"/>
        <source>holds %n layer(s) from below</source>
        <translation>
            <numerusform>从下方支撑 %n 个图层</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>holds %n layer(s) from behind</source>
        <translation>
            <numerusform>从后方支撑 %n 个图层</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>horizontal, fixed</source>
        <translation>水平，固定</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>stability not assessed</source>
        <translation>尚未评估稳定性</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rigid by the linkage</source>
        <translation>铰链机构判定为刚性</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>moves, though %1</source>
        <translation>可活动，尽管符合%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not rigid · no rule holds it</source>
        <translation>非刚性 · 不符合任何规则</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 (your choice)</source>
        <translation>%1（你的选择）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (your choice did not hold)</source>
        <translation>%1（你的选择未能支撑住）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>in card layer %1</source>
        <translation>属于卡片图层 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>in card layer %1, %2</source>
        <translation>在卡片图层 %1 中，%2</translation>
    </message>
    <message>
        <location line="+186"/>
        <source>Zoom in</source>
        <translation>放大</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom out</source>
        <translation>缩小</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit all</source>
        <translation>全部适应视图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit selection</source>
        <translation>适应所选内容</translation>
    </message>
    <message>
        <location line="+202"/>
        <source>%1 → %2: shared border %3 px</source>
        <translation>%1 → %2：共同边界 %3 px</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Ground: the card&apos;s lower half, lying flat; layers that reach it stand on it.</source>
        <translation>地板：卡片的下半部，平放；接触到它的图层立于其上。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Backdrop: the card&apos;s upper half, standing; every layer is in front of it.</source>
        <translation>背板：卡片的上半部，直立；所有图层都在它的前方。</translation>
    </message>
    <message>
        <location line="-467"/>
        <source>vertical, fixed · %1</source>
        <translation>垂直，固定 · %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>depth %1</source>
        <translation>深度 %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>area %1</source>
        <translation>面积 %1</translation>
    </message>
    <message>
        <location line="+445"/>
        <source>Layer %1: %2 in front of the backdrop (rank %3 of %4), area %5, mean depth %6</source>
        <translation>图层 %1：位于背板前方 %2（等级 %3，共 %4 级），面积 %5，平均深度 %6</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>
Stability not assessed.</source>
        <translation>
尚未评估稳定性。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Rigid: %1</source>
        <translation>
刚性：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Not rigid: %1</source>
        <translation>
非刚性：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Stable by the paper&apos;s %1</source>
        <translation>
按论文规则判定为稳定：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
None of the paper&apos;s three rules makes it stable</source>
        <translation>
论文的三条规则都无法使它稳定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
Before the refinement it was not rigid: %1</source>
        <translation>
细化之前它不刚性：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>standing on %1&apos;s shelf</source>
        <translation>立于%1的台阶上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a support strip at its own x</source>
        <translation>在其自身 x 处的支撑条</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Forecast on this card: neither a shelf under it nor a strip would hold it by itself.</source>
        <translation>
在此卡片上的预测：它下方的台阶和支撑条都无法单独支撑它。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Forecast on this card, these would hold it: %1</source>
        <translation>
在此卡片上的预测，以下修补可以支撑它：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>
The refinement made it part of the card&apos;s layer %1.</source>
        <translation>
细化后，它成为卡片图层 %1 的一部分。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Held in the card: %1</source>
        <translation>
在卡片中：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
You chose a shelf for it; the card is built so.</source>
        <translation>
你为它选择了台阶，卡片已按此生成。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
You chose a shelf for it, but the card does not hold it that way.</source>
        <translation>
你为它选择了台阶，但卡片并未以这种方式支撑它。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
You chose a support strip for it; the card is built so.</source>
        <translation>
你为它选择了支撑条，卡片已按此生成。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
You chose a support strip for it, but the card does not hold it that way.</source>
        <translation>
你为它选择了支撑条，但卡片并未以这种方式支撑它。</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>At rank %1 %2 would stay rigid (judged on the last layout).</source>
        <translation>在深度等级 %1，%2 将保持刚性（按上一次的版面判断）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At rank %1 %2 would move: the refinement would have to repair or merge it.</source>
        <translation>在深度等级 %1，%2 会移动：细化将不得不修补或合并它。</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Hold this layer</source>
        <translation>支撑此图层</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 (would hold it)</source>
        <translation>%1（可以支撑它）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (would not hold it)</source>
        <translation>%1（无法支撑它）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stand on %1&apos;s shelf</source>
        <translation>立于%1的台阶上</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Puts this layer behind %1 and lays out %1&apos;s top connection as a shelf that runs back to the backdrop beside it.</source>
        <translation>把此图层放到%1后方，并把%1的顶部连接排成一个台阶，在其旁边一直延伸到背板。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stand on a shelf (no layer under it)</source>
        <translation>立于台阶上（其下方没有图层）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add a support strip here</source>
        <translation>在此添加支撑条</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (no column for it)</source>
        <translation>%1（没有可用的列）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A narrow strip at this layer&apos;s distance from its bottom edge down to the ground, in front of whatever is deeper.</source>
        <translation>一条与此图层同距离的窄条，从其底边向下直到地板，位于所有较深部分的前面。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge into</source>
        <translation>合并到</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The two layers become one.</source>
        <translation>两个图层合为一个。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Leave it to the program</source>
        <translation>交给程序决定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drops your choice of what holds this layer and your move of its rank.</source>
        <translation>撤销你对此图层支撑方式的选择以及对其深度等级的移动。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Select one layer to delete.</source>
        <translation>请选择一个要删除的图层。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Select two neighbouring layers (Ctrl+click) to merge them.</source>
        <translation>请选择两个相邻的图层（Ctrl+单击）以合并。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Delete layer</source>
        <translation>删除图层</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Remove layer from card</source>
        <translation>从卡片中移除图层</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge layers</source>
        <translation>合并图层</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Merge layers (select two)</source>
        <translation>合并图层（请选择两个）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Move to rank</source>
        <translation>移至等级</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rank %1 (%2)</source>
        <translation>等级 %1（%2）</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>GROUND</source>
        <translation>地板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal</source>
        <translation>水平</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>BACKDROP</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>RANK %1</source>
        <translation>等级 %1</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LayoutView</name>
    <message>
        <location filename="../ui/views/LayoutView.cpp" line="+365"/>
        <source>rule 1 (ground and backdrop)</source>
        <translation>规则 1（地板与背板）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 2 (ground or backdrop, and a stable layer)</source>
        <translation>规则 2（地板或背板，加上一个稳定图层）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 3 (two stable layers)</source>
        <translation>规则 3（两个稳定图层）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none of the three rules</source>
        <translation>三条规则均不满足</translation>
    </message>
    <message>
        <location line="+360"/>
        <source>horizontal</source>
        <translation>水平</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>vertical</source>
        <translation>垂直</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (reinforcement)</source>
        <translation>（加固）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
connects layer %1 to %2</source>
        <translation>
连接图层 %1 与%2</translation>
    </message>
    <message>
        <location line="-476"/>
        <location line="+478"/>
        <source>the backdrop</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="-490"/>
        <location line="+12"/>
        <location line="+478"/>
        <source>layer %1</source>
        <translation>图层 %1</translation>
    </message>
    <message>
        <location line="-487"/>
        <source>layers %1</source>
        <translation>图层 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Shelf of layer %1 holding layer %2</source>
        <translation>图层 %1 的台阶，支撑图层 %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Shoulder of layer %1&apos;s shelf holding layer %2</source>
        <translation>图层 %1 的台阶的肩部，支撑图层 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shoulder of layer %1&apos;s shelf holding layer %2: beside it the shelf folds into %3</source>
        <translation>图层 %1 的台阶的肩部，支撑图层 %2：在它旁边，台阶折入%3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Ground strip of layer %1, down to the ground through empty front view</source>
        <translation>图层 %1 的落地条，穿过空白的正视区域直到地板</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>a deeper layer</source>
        <translation>一个较深的图层</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Layer (darker: nearer the front)</source>
        <translation>图层（颜色越深越靠前）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connection (orange weak, green strong score)</source>
        <translation>连接（橙色分数低，绿色分数高）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Layer that is not rigid</source>
        <translation>非刚性的图层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Selected layer and what holds it</source>
        <translation>选中的图层及支撑它的部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: a lower layer&apos;s top, under the layer it holds</source>
        <translation>%1：下方图层的顶部，位于它所支撑的图层之下</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the shelf beside it, folding into the backdrop or a deeper layer</source>
        <translation>%1：它旁边的台阶，折入背板或较深的图层</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the layer&apos;s own paper down to the ground</source>
        <translation>%1：图层自身的纸向下直到地板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: like a ground strip, hiding part of a deeper layer</source>
        <translation>%1：与落地条相似，但遮住较深图层的一部分</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>Legend</source>
        <translation>图例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show or hide what the marks and lines of the layout mean</source>
        <translation>显示或隐藏版面中各标记和线条的含义</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>Shelf</source>
        <translation>台阶</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shoulder</source>
        <translation>肩部</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ground strip</source>
        <translation>落地条</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Support strip</source>
        <translation>支撑条</translation>
    </message>
    <message>
        <location line="+263"/>
        <source>Layer %1, %2 in front of the backdrop</source>
        <translation>图层 %1，位于背板前方 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>score %1, width %2, %3</source>
        <translation>%3连接，分数 %1，宽度 %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Backdrop</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ground</source>
        <translation>地板</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Layer %1 is not rigid: %2</source>
        <translation>图层 %1 非刚性：%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Paper rules: %1</source>
        <translation>
论文规则：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Moving patches: %1</source>
        <translation>
可活动的面片：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none listed</source>
        <translation>未列出</translation>
    </message>
    <message>
        <location line="+15"/>
        <source> at v = %1</source>
        <translation>（位于 v = %1）</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>
Click to select layer %1</source>
        <translation>
单击以选中图层 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>ground strip of layer %1</source>
        <translation>图层 %1 的落地条</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hides part of a deeper layer</source>
        <translation>遮住较深图层的一部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hides part of layer %1</source>
        <translation>遮住图层 %1 的一部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hides part of %1</source>
        <translation>遮住%1的一部分</translation>
    </message>
    <message>
        <location line="-519"/>
        <location line="+481"/>
        <source>Cut</source>
        <translation>切割线</translation>
    </message>
    <message>
        <location line="-502"/>
        <source>Support strip of layer %1, hides %2 of %3</source>
        <translation>图层 %1 的支撑条，遮住%3的 %2</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+484"/>
        <source>Mountain fold</source>
        <translation>山折</translation>
    </message>
    <message>
        <location line="-483"/>
        <location line="+483"/>
        <source>Valley fold</source>
        <translation>谷折</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LinkageDiagram</name>
    <message>
        <location filename="../ui/views/LinkageDiagram.cpp" line="+392"/>
        <source>This layer has no patch on the sheet: there is no linkage to draw.</source>
        <translation>此图层在纸面上没有面片：没有可画的铰链机构。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a layer to see its side view.</source>
        <translation>选择一个图层以查看其侧视图。</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+101"/>
        <source>h = %1</source>
        <translation>h = %1</translation>
    </message>
    <message>
        <location line="-82"/>
        <source>ground</source>
        <translation>地板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>backdrop</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>d = %1</source>
        <translation>d = %1</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>the chain that holds it</source>
        <translation>支撑它的链</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>other patches</source>
        <translation>其他面片</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>added by the repair</source>
        <translation>修补所加</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>hinge (fold)</source>
        <translation>铰链（折线）</translation>
    </message>
</context>
<context>
    <name>origamic::ui::MainWindow</name>
    <message>
        <location filename="../ui/window/MainWindow.cpp" line="+74"/>
        <source>Origamic projects (*.oaproj)</source>
        <translation>Origamic 项目 (*.oaproj)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D models (%1)</source>
        <translation>3D 模型 (%1)</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>&lt;b&gt;Welcome to Origamic Studio.&lt;/b&gt; The card made from the model is in the middle. Change a parameter on the right, or drag in the model view, and the card follows. Open your own model with File › Open, or drop it on the window. Once the status bar says the card is rigid, File › Export writes it for printing, cutting and folding.</source>
        <translation>&lt;b&gt;欢迎使用 Origamic Studio。&lt;/b&gt;中间是由模型生成的卡片。在右侧修改参数，或在模型视图中拖动，卡片会随之更新。用“文件 › 打开”打开自己的模型，或把模型拖到窗口上。状态栏显示卡片为刚性后，“文件 › 导出”即可写出用于打印、切割和折叠的文件。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Got it</source>
        <translation>知道了</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Put this card away; it does not come back.</source>
        <translation>收起这张提示卡，之后不再显示。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The model whose placement the view and the fields edit.</source>
        <translation>视图与各栏位所编辑其位置的模型。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Offset</source>
        <translation>偏移</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Moves the model after it is centred, stood on the ground and put against the backdrop: x to the right, y up, z towards the viewer.</source>
        <translation>在模型居中、立于地板并靠上背板之后再移动它：x 向右，y 向上，z 朝向观看者。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Model &amp; light</source>
        <translation>模型与光源</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Segments</source>
        <translation>区块</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>3D preview</source>
        <translation>3D 预览</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;已打开&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>History</source>
        <translation>历史</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Suggestions</source>
        <translation>建议</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Layer graph</source>
        <translation>图层图</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Teaching</source>
        <translation>教学</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New Project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+521"/>
        <location line="+1"/>
        <source>Save project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="-517"/>
        <source>&amp;Import Model…</source>
        <translation>导入模型(&amp;I)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;SVG (cutting plotters, Inkscape)…</source>
        <translation>&amp;SVG（切割绘图机、Inkscape）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;PDF (print at 1:1)…</source>
        <translation>&amp;PDF（按 1:1 打印）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;DXF (cutting machines)…</source>
        <translation>&amp;DXF（切割机）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>P&amp;NG preview…</source>
        <translation>P&amp;NG 预览…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Preferences…</source>
        <translation>首选项(&amp;P)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Merge Selected Segments</source>
        <translation>合并所选区块(&amp;M)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Clear Segment &amp;Selection</source>
        <translation>清除区块选择(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset All &amp;Parameters</source>
        <translation>重置所有参数(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit Layout</source>
        <translation>展开图适应窗口(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit &amp;Segments</source>
        <translation>区块适应窗口(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Light Drag &amp;Mode</source>
        <translation>拖动光源模式(&amp;M)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>When on, dragging in the model view moves the light instead of turning the model.</source>
        <translation>开启时，在模型视图中拖动会移动光源，而不是旋转模型。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Teaching Tour</source>
        <translation>教学导览(&amp;T)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;About Origamic Studio</source>
        <translation>关于 Origamic Studio(&amp;A)</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Stopped: %1</source>
        <translation>已停止：%1</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>No model: use File › Import Model</source>
        <translation>没有模型：请使用 文件 › 导入模型</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Making the card…</source>
        <translation>正在制作卡片…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (updating…)</source>
        <translation>%1（正在更新…）</translation>
    </message>
    <message>
        <location line="+64"/>
        <location line="+379"/>
        <source>The card is not rigid yet, so it cannot be exported.</source>
        <translation>卡片尚非刚性，因此无法导出。</translation>
    </message>
    <message numerus="yes">
        <location line="-375"/>
        <source>Rigid card: %n layer(s)</source>
        <translation>
            <numerusform>刚性卡片：%n 个图层</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not rigid: %1</source>
        <translation>非刚性：%1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>projection</source>
        <translation>投影</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>all cuts tried</source>
        <translation>尝试全部切法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shape</source>
        <translation>形状</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cut curves</source>
        <translation>切割曲线</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>layout</source>
        <translation>展开图</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 %2 ms</source>
        <translation>%1 %2 ms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>projection kept</source>
        <translation>沿用投影</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>projection and shape kept</source>
        <translation>沿用投影与形状</translation>
    </message>
    <message>
        <location line="+109"/>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1[*] — Origamic Studio</source>
        <translation>%1[*] — Origamic Studio</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Clear Recent Files</source>
        <translation>清除最近的文件</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The project has changes that are not saved. Save them first?</source>
        <translation>项目有尚未保存的更改。要先保存吗？</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Could not save</source>
        <translation>无法保存</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is still loading. Wait for it or cancel it, then try %2 again.</source>
        <extracomment>%1 is the file being loaded, %2 the one asked for meanwhile.</extracomment>
        <translation>%1 仍在加载。请等待加载完成或取消，然后再次尝试%2。</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+13"/>
        <source>Loading %1…</source>
        <extracomment>%1 is the model or project file, by name in the progress dialog and by path in the status bar.</extracomment>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Cancelled loading %1; nothing changed</source>
        <extracomment>%1 is the file name; the document is as it was before the load.</extracomment>
        <translation>已取消加载 %1；没有任何更改</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: not enough memory to load this model; simplify the mesh or close other programs</source>
        <extracomment>%1 is the file&apos;s path.</extracomment>
        <translation>%1：内存不足，无法加载此模型；请简化网格或关闭其他程序</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Could not open</source>
        <translation>无法打开</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not import</source>
        <translation>无法导入</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Projects and models (*.oaproj %1);;%2;;%3</source>
        <translation>项目与模型 (*.oaproj %1);;%2;;%3</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The card is still being made; export it once the status bar no longer says it is updating.</source>
        <translation>卡片仍在制作中；请等状态栏不再显示“正在更新”后再导出。</translation>
    </message>
    <message>
        <location line="-81"/>
        <location line="+45"/>
        <location line="+1"/>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <location line="-24"/>
        <location line="+34"/>
        <location line="+1"/>
        <source>Import model</source>
        <translation>导入模型</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 files (*.%2)</source>
        <translation>%1 文件 (*.%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export %1</source>
        <translation>导出 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+4"/>
        <location line="+15"/>
        <location line="+4"/>
        <source>Could not export</source>
        <translation>无法导出</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>%1: unknown export type; use .svg, .pdf, .dxf or .png</source>
        <translation>%1：未知的导出类型；请使用 .svg、.pdf、.dxf 或 .png</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Autosave failed: %1</source>
        <translation>自动保存失败：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Autosaved</source>
        <translation>已自动保存</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Restored unsaved work from %1</source>
        <translation>已从 %1 恢复未保存的工作</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>US Letter</source>
        <translation>US Letter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A5</source>
        <translation>A5</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PDF paper</source>
        <translation>PDF 纸张</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>As the system&apos;s region (%1)</source>
        <extracomment>%1 is the unit the system&apos;s region measures in, &quot;mm&quot; or &quot;in&quot;.</extracomment>
        <translation>跟随系统区域（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inches</source>
        <translation>英寸</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lengths in</source>
        <translation>长度单位</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Off</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Autosave every</source>
        <translation>自动保存间隔</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>About Origamic Studio</source>
        <translation>关于 Origamic Studio</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Origamic Studio %1&lt;/b&gt;&lt;p&gt;Turns a 3D model into an origamic-architecture pop-up card: one sheet, cut and folded, that stands up as a layered relief when opened at 90°.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Origamic Studio %1&lt;/b&gt;&lt;p&gt;将 3D 模型制作成纸雕立体卡片：一张纸经切割与折叠，打开到 90° 时立起成为分层的浮雕。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>origamic::ui::ModelLightView</name>
    <message>
        <location filename="../ui/views/ModelLightView.cpp" line="+634"/>
        <source>Drag to rotate the model. Shift+drag, or drag the sun, to move the light.</source>
        <translation>拖动可旋转模型。按住 Shift 拖动，或拖动太阳图标，可移动光源。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Model rotation</source>
        <translation>模型旋转</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About X:</source>
        <translation>绕 X 轴：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>About Y:</source>
        <translation>绕 Y 轴：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>About Z:</source>
        <translation>绕 Z 轴：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Light direction</source>
        <translation>光源方向</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>X:</source>
        <translation>X：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y:</source>
        <translation>Y：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Z:</source>
        <translation>Z：</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Drag moves the light</source>
        <translation>拖动时移动光源</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shading</source>
        <translation>着色</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A surface is lit where n·l ≥ k.</source>
        <translation>当 n·l ≥ k 时，表面受光。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Threshold k:</source>
        <translation>阈值 k：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Drag: rotate the model
Right-drag: move the model
Wheel: move it nearer or farther (Shift: finer)
Shift+drag or drag the sun: move the light</source>
        <translation>拖动：旋转模型
右键拖动：移动模型
滚轮：把模型移近或移远（按住 Shift：更精细）
Shift+拖动或拖动太阳图标：移动光源</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Drawn simplified: %1 of its %2 triangles. The card is made from all of them.</source>
        <translation>简化显示：共 %2 个三角形，显示其中 %1 个。卡片用全部三角形制作。</translation>
    </message>
</context>
<context>
    <name>origamic::ui::ParametersPanel</name>
    <message>
        <location filename="../ui/views/ParametersPanel.cpp" line="+139"/>
        <source>Reset to the default, %1</source>
        <translation>重置为默认值 %1</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Reset all to defaults</source>
        <translation>全部重置为默认值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set every parameter above back to its default value (one undo step each).</source>
        <translation>将上方所有参数恢复为默认值（每个参数一个撤销步骤）。</translation>
    </message>
</context>
<context>
    <name>origamic::ui::PipelineRunner</name>
    <message>
        <location filename="../ui/document/PipelineRunner.cpp" line="+180"/>
        <source>not enough memory to make this card: use a simplified model, a lower resolution or a smaller card</source>
        <translation>内存不足，无法制作这张卡片：请使用简化的模型、较低的分辨率或较小的卡片</translation>
    </message>
</context>
<context>
    <name>origamic::ui::PopupPreview</name>
    <message>
        <location filename="../ui/views/PopupPreview.cpp" line="+500"/>
        <source>Drag to orbit, scroll to zoom.</source>
        <translation>拖动可环绕旋转视角，滚动滚轮可缩放。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>0°: closed flat; 90°: the working pose; 180°: flat open</source>
        <translation>0°：完全合上；90°：正常展示的角度；180°：完全摊平</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+172"/>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <location line="-169"/>
        <source>Open and close the card</source>
        <translation>反复打开与合上卡片</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Opening:</source>
        <translation>打开角度：</translation>
    </message>
    <message>
        <location line="+166"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
</context>
<context>
    <name>origamic::ui::SegmentCanvas</name>
    <message>
        <location filename="../ui/views/SegmentCanvas.cpp" line="+36"/>
        <source>Click a segment to select it, shift-click a neighbour to add it, M merges, Esc clears.</source>
        <translation>单击区块可将其选中，按住 Shift 单击相邻区块可加入选择，按 M 合并，按 Esc 清除选择。</translation>
    </message>
    <message>
        <location line="+155"/>
        <source>Select at least two neighbouring segments to merge.</source>
        <translation>请至少选择两个相邻的区块再合并。</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>No segments yet: generate a card first.</source>
        <translation>尚无区块：请先生成卡片。</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Segment %1 does not touch the selection; only neighbours can be merged.</source>
        <translation>区块 %1 与所选区块不相邻；只能合并相邻的区块。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Segment %1: depth %2, %3 px (%4)</source>
        <translation>区块 %1：深度 %2，%3 px（%4）</translation>
    </message>
</context>
<context>
    <name>origamic::ui::SuggestionsPanel</name>
    <message>
        <location filename="../ui/views/SuggestionsPanel.cpp" line="+70"/>
        <source>Suggest</source>
        <translation>搜索建议</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Search the light, k, a turn of the model, the depth mode and κ for the best rigid cards.</source>
        <translation>在光源、k、模型转动、深度模式和 κ 中搜索最好的刚性卡片。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Click a suggestion to apply its parameters (one undo step).</source>
        <translation>点击一个建议即应用其参数（一步撤销）。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Searching…</source>
        <translation>正在搜索…</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>score %1</source>
        <translation>分数 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>light %1,%2,%3, k %4, turn %5°</source>
        <translation>光源 %1,%2,%3，k %4，转动 %5°</translation>
    </message>
    <message numerus="yes">
        <location line="+20"/>
        <source>Cancelled: %n card(s) found.</source>
        <translation>
            <numerusform>已取消：找到 %n 张卡片。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n suggestion(s), best first.</source>
        <translation>
            <numerusform>%n 个建议，最好的在前。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+27"/>
        <source>Current card: score %1, %n layer(s)</source>
        <translation>
            <numerusform>当前卡片：分数 %1，%n 个图层</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Current card: not rigid</source>
        <translation>当前卡片：非刚性</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Apply suggestion %1</source>
        <translation>应用建议 %1</translation>
    </message>
</context>
<context>
    <name>origamic::ui::TeachingPanel</name>
    <message>
        <location filename="../ui/views/TeachingPanel.cpp" line="+208"/>
        <source>Rule 1: connected with both the ground and the backdrop.</source>
        <translation>规则 1：同时与地板和背板相连。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rule 2: connected with the ground or the backdrop, and with a stable layer.</source>
        <translation>规则 2：与地板或背板相连，并且与一个稳定图层相连。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rule 3: connected with at least two different stable layers.</source>
        <translation>规则 3：至少与两个不同的稳定图层相连。</translation>
    </message>
    <message>
        <location line="+145"/>
        <source>Why this layer stands</source>
        <translation>这个图层为什么能立起来</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Score</source>
        <translation>分数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Width</source>
        <translation>宽度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Joins</source>
        <translation>连接对象</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No connection touches it: nothing of it is glued to another layer or the backdrop.</source>
        <translation>没有任何连接触及它：它的任何部分都没有与其他图层或背板相连。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Show motion</source>
        <translation>显示运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Animate the patches that still move in the 3D preview</source>
        <translation>在 3D 预览中以动画显示仍可活动的面片</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>How the card was made</source>
        <translation>卡片是怎样做成的</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>◀ Back</source>
        <translation>◀ 上一步</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Next ▶</source>
        <translation>下一步 ▶</translation>
    </message>
    <message>
        <location line="+258"/>
        <source>Select a layer in the graph to see what holds it up.</source>
        <translation>在图层图中选择一个图层，即可查看是什么支撑着它。</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>horizontal</source>
        <translation>水平</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>vertical</source>
        <translation>垂直</translation>
    </message>
    <message>
        <location line="-487"/>
        <location line="+46"/>
        <source>the backdrop</source>
        <translation>背板</translation>
    </message>
    <message>
        <location line="-45"/>
        <location line="+45"/>
        <source>layer %1</source>
        <translation>图层 %1</translation>
    </message>
    <message>
        <location line="+448"/>
        <source>to %1</source>
        <translation>连至%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>from %1</source>
        <translation>来自%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (reinforcement)</source>
        <translation>（加固）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The card&apos;s stability has not been assessed.</source>
        <translation>尚未评估卡片的稳定性。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stable by rule %1.</source>
        <translation>按规则 %1 判定为稳定。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The stability report says: %1.</source>
        <translation>稳定性报告：%1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stands on the ground</source>
        <translation>立于地板上</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>does not reach the ground</source>
        <translation>没有接触到地板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reaches the backdrop</source>
        <translation>接触到背板</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>has no connection to the backdrop</source>
        <translation>与背板没有连接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>is connected with no stable layer</source>
        <translation>没有与任何稳定图层相连</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>is connected with only one stable layer</source>
        <translation>只与一个稳定图层相连</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>is connected with %n stable layer(s)</source>
        <translation>
            <numerusform>与 %n 个稳定图层相连</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>The physical test disagrees: rule %1 calls it stable, yet patch(es) %2 can move.</source>
        <translation>
            <numerusform>物理检验的结论不同：规则 %1 判定它稳定，但面片 %2 仍可活动。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>The physical test agrees: patch(es) %1 can move.</source>
        <translation>
            <numerusform>物理检验的结论一致：面片 %1 可以活动。</numerusform>
        </translation>
    </message>
    <message>
        <location line="-14"/>
        <source>None of the three rules applies: it %1, %2, and %3.</source>
        <translation>三条规则均不适用：它%1，%2，并且%3。</translation>
    </message>
    <message>
        <location line="-561"/>
        <source>the fixed ground</source>
        <translation>固定的地板</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the rigid shelf</source>
        <translation>刚性的台阶</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the fixed backdrop</source>
        <translation>固定的背板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>layer %1, which is rigid</source>
        <translation>刚性的图层 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pinned at its foot to %1 and, through its connection at h = %2, to %3, the layer and that connection form a triangle: it is rigid.</source>
        <translation>它的底部铰接于%1，并通过 h = %2 处的连接铰接于%3，图层与该连接构成三角形：它是刚性的。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Layer %1 stands on the ground where the model does.</source>
        <translation>图层 %1 在模型着地之处立于地板上。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Layer %1 does not reach the ground in the model, so it was given a strip of its own at its distance d = %2, down to the ground through empty front view: the strip hides nothing.</source>
        <translation>图层 %1 在模型中不触及地板，因此为它加了一条自身的支撑条，位于其距离 d = %2，穿过空白的正视区域向下直到地板：该支撑条不遮挡任何东西。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Layer %1 does not reach the ground in the model, so a support strip at its own distance d = %2 runs down to the ground in front of a deeper layer, hiding %3 of it.</source>
        <translation>图层 %1 在模型中不触及地板，因此一条位于其自身距离 d = %2 的支撑条在较深图层的前面向下直到地板，遮住了该图层的 %3。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Layer %1 stands on the shelf of layer %2 at h = %3, but that shelf has no shoulder: pinned only to layer %2, it swings, and the stack is a two-step staircase with two degrees of freedom.</source>
        <translation>图层 %1 立于图层 %2 在 h = %3 处的台阶上，但该台阶没有肩部：它只铰接于图层 %2，会摆动，这一叠是有两个自由度的两级阶梯。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Layer %1 stands on the shelf of layer %2: the top connection of layer %2 at h = %3, which beside layer %1 also folds into %4, the shoulder. Pinned to two rigid verticals at different distances (d = %5 and d = %6), the shelf is rigid, and layer %1 stands on its fold.</source>
        <translation>图层 %1 立于图层 %2 的台阶上：即图层 %2 在 h = %3 处的顶部连接，它在图层 %1 旁边还折入%4，即肩部。该台阶铰接于两个距离不同（d = %5 和 d = %6）的刚性竖直面，因此是刚性的，图层 %1 立于其折线上。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Layer %1 stands on the shelf of layer %2 at h = %3, which beside it also folds into the backdrop or another layer, the shoulder: pinned to two rigid verticals at different distances, the shelf is rigid, and layer %1 stands on its fold.</source>
        <translation>图层 %1 立于图层 %2 在 h = %3 处的台阶上，该台阶在它旁边还折入背板或另一图层，即肩部：铰接于两个距离不同的刚性竖直面，台阶是刚性的，图层 %1 立于其折线上。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Layer %1 reaches neither the ground nor a shelf: only its connections to rigid patches hold it, and the linkage test finds no motion.</source>
        <translation>图层 %1 既不触及地板也不立于台阶上：只有它与刚性面片的连接支撑它，铰链机构检验没有发现运动。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nothing holds layer %1: it does not reach the ground, stands on no shelf with a shoulder, and its connections, all horizontal at 90°, let it slide up and down. The card is not rigid.</source>
        <translation>没有东西支撑图层 %1：它不触及地板，也不立于带肩部的台阶上，而它的连接在 90° 时全是水平的，使它可以上下滑动。卡片不是刚性的。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Layer %1 has no patch on the sheet: layers in front took all of its area, so there is nothing to hold.</source>
        <translation>图层 %1 在纸面上没有面片：前面的图层占去了它的全部面积，因此没有需要支撑的部分。</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+2"/>
        <source>The linkage test finds no motion: it is rigid.</source>
        <translation>铰链机构检验没有发现运动：它是刚性的。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Yet the linkage test finds that it still moves.</source>
        <translation>但铰链机构检验发现它仍会移动。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>To stand where it does it was re-ranked from %1 to %2, %3 from its measured depth.</source>
        <translation>为了立在现在的位置，它的等级从 %1 调整为 %2，与实测深度相差 %3。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>You chose this.</source>
        <translation>这是你的选择。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>its top cannot be made straight at any height of B (§5.2)</source>
        <translation>在 B 的任何高度上，它的顶边都无法拉直（§5.2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>it would erode the layer by Δ = %1, more than ε = %2, at every height of B (eq. 5.5)</source>
        <translation>在 B 的每个高度上，它对图层的侵蚀 Δ = %1，都超过 ε = %2（式 5.5）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>its border has no rows</source>
        <translation>它的边界没有任何像素行</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the border is %1 high, and the ensuring, connecting and eroding parts need %2 (§5.3)</source>
        <translation>边界高 %1，而保证部分、连接部分和侵蚀部分共需 %2（§5.3）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>its strip would leave the card</source>
        <translation>它的纸条会超出卡片</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the layer is not W_C = %1 wide under its strip (eq. 5.6)</source>
        <translation>图层在纸条下方不足 W_C = %1 宽（式 5.6）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the deeper layer does not reach above its strip</source>
        <translation>较深的图层没有延伸到纸条上方</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>it is %1 wide, narrower than the narrowest connection, %2 (§5.4)</source>
        <translation>它宽 %1，比最窄连接宽度 %2 还窄（§5.4）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>its place on the sheet belongs to another layer or connection (rule 1, §5.2)</source>
        <translation>它在纸张上的位置已属于另一个图层或连接（规则 1，§5.2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>it would cut layer %1 into pieces (rule 2, §5.2)</source>
        <translation>它会把图层 %1 切成碎块（规则 2，§5.2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>narrowed to fit, it would erode Δ = %1, more than ε = %2 (eq. 5.5)</source>
        <translation>收窄到放得下之后，它的侵蚀 Δ = %1，超过 ε = %2（式 5.5）</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Erosion Δ</source>
        <translation>侵蚀 Δ</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>The layer seen from the side: bars are patches, circles the folds that hinge them</source>
        <translation>从侧面看此图层：杆是面片，圆圈是铰接它们的折线</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Motion before repair</source>
        <translation>修补前的运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play in the side view how the layer moves without its repair</source>
        <translation>在侧视图中播放此图层未经修补时如何运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Motion after repair</source>
        <translation>修补后的运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play in the side view how the layer moves in the finished card</source>
        <translation>在侧视图中播放此图层在成品卡片中如何运动</translation>
    </message>
    <message>
        <location line="+204"/>
        <source>None of its pixels made it into the card, so no layer of the card holds them.</source>
        <translation>它的像素都没有进入卡片，因此卡片中没有图层支撑它们。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Its connection %1, with %2 at h = %3, erodes Δ = %4, beyond the thesis&apos; limit ε = %5 (eq. 5.5): the thesis would refuse it, but no connection within ε could hold the layer, and the card must stand first.</source>
        <translation>它的连接 %1（与%2相连，位于 h = %3）的侵蚀 Δ = %4，超出学位论文的上限 ε = %5（式 5.5）：学位论文会拒绝它，但 ε 以内没有能撑住这个图层的连接，而卡片首先必须立得住。</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>It needed no repair: nothing moves, before or after.</source>
        <translation>它不需要修补：修补前后都没有运动。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Nothing was repaired for it, and it moves as drawn: %n bar(s) of this side view are free.</source>
        <translation>
            <numerusform>没有为它做任何修补，它按图示运动：此侧视图中有 %n 根杆是自由的。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Nothing moves without its repair either: other parts of the card hold it.</source>
        <translation>即使没有它的修补也没有运动：卡片的其他部分支撑着它。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Without its repair it moves as drawn: %n bar(s) of this side view are free.</source>
        <translation>
            <numerusform>没有它的修补时，它按图示运动：此侧视图中有 %n 根杆是自由的。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>In the first layout, before any repair, it was rigid.</source>
        <translation>在最初的版面中，任何修补之前，它就是刚性的。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>In the first layout, before any repair, %n of its patch(es) moved.</source>
        <translation>
            <numerusform>在最初的版面中，任何修补之前，它有 %n 个面片会移动。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Rigid: nothing moves.</source>
        <translation>刚性：没有运动。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In the finished card it still moves, as drawn; Show motion plays it in the 3D preview.</source>
        <translation>在成品卡片中它仍按图示运动；“显示运动”会在三维预览中播放。</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Layer %1 — %2 in front of the backdrop, rank %3</source>
        <translation>图层 %1 — 位于背板前方 %2，等级 %3</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1 &gt; ε</source>
        <translation>%1 &gt; ε</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>The physical test agrees: the hinge linkage holds every patch of it.</source>
        <translation>物理检验的结论一致：铰链机构固定住了它的每一个面片。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The physical test disagrees: the hinge linkage holds it although no rule applies.</source>
        <translation>物理检验的结论不同：虽然没有规则适用，铰链机构仍然固定住了它。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>In the card it is part of layer %1: %2.</source>
        <translation>在卡片中它属于图层 %1：%2。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>A horizontal connection to %1 at x = %2: %3</source>
        <translation>连至%1、位于 x = %2 的水平连接：%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A vertical connection to %1 at x = %2: %3</source>
        <translation>连至%1、位于 x = %2 的垂直连接：%3</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>and %n more</source>
        <translation>
            <numerusform>另有 %n 个</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connections tried from it and not placed:</source>
        <translation>从它出发尝试过但未放置的连接：</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Shading</source>
        <translation>着色</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges</source>
        <translation>边缘</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pieces</source>
        <translation>碎片</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segments</source>
        <translation>区块</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layout</source>
        <translation>展开图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connections</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stable card</source>
        <translation>稳定的卡片</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Bi-level shading (eq. 4.1) marks a pixel lit when its surface turns towards the light by more than k, so lit and dark regions outline the animal&apos;s parts.</source>
        <translation>双阶着色（式 4.1）：表面朝向光源的程度超过 k 的像素标为亮，其余标为暗，亮区与暗区就此勾勒出动物身体的各个部位。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Canny runs twice, on the shading (orange) and on the remapped depth of eq. 4.2 (blue), finding both creases of form and steps in depth.</source>
        <translation>Canny 边缘检测执行两次：一次在着色图上（橙色），一次在按式 4.2 重映射的深度上（蓝色），既找出形体的转折，也找出深度的落差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The edges cut the silhouette into pieces: each colour is one connected region that no edge crosses.</source>
        <translation>边缘把剪影分割成碎片：每种颜色是一块连通区域，中间没有任何边缘穿过。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pieces that vanish under a small erosion are dropped and the rest grow until they fill the silhouette, giving the segments the user may merge.</source>
        <translation>稍加侵蚀就消失的碎片会被舍弃，其余碎片向外扩张直到填满剪影，得到的就是用户可以再合并的区块。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Each segment becomes a layer at its mean depth (eq. 4.3), quantized into depth ranks: warm layers stand in front, cool ones near the backdrop.</source>
        <translation>每个区块按其平均深度（式 4.3）成为一个图层，再量化到若干深度等级：暖色的图层在前方，冷色的图层靠近背板。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Each layer goes onto the sheet at its distance d in front of the backdrop, so that its folds lie on the lines v = h − d.</source>
        <translation>每个图层根据它在背板前方的距离 d 摆到纸张上，让它的折线正好落在直线 v = h − d 上。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connections scored by eqs. 5.1–5.7 and placed best first join each layer to a deeper one or the backdrop; green scores high, orange low.</source>
        <translation>连接按式 5.1–5.7 评分，从分数最高的开始放置，把每个图层连到更深的图层或背板上；绿色表示分数高，橙色表示分数低。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The physical test treats every fold as a hinge: green layers cannot move once the card stands at 90°, red ones still can.</source>
        <translation>物理检验把每条折线都看作铰链：卡片打开到 90° 后，绿色图层固定不动，红色图层仍可活动。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步（共 %2 步）：%3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No card yet.</source>
        <translation>尚无卡片。</translation>
    </message>
</context>
</TS>
