<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>Arguments</name>
    <message>
        <location filename="../app/cli/Arguments.cpp" line="+15"/>
        <source>unexpected value &quot;%1&quot;</source>
        <translation>不應有的值「%1」</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 needs a value</source>
        <translation>%1 需要一個值</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation>%1：「%2」不是數字</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+11"/>
        <source>%1: %2 is outside [%3, %4]</source>
        <translation>%1：%2 超出範圍 [%3, %4]</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>%1: &quot;%2&quot; is not a whole number</source>
        <translation>%1：「%2」不是整數</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: expected three numbers X,Y,Z, got &quot;%2&quot;</source>
        <translation>%1：應為 X,Y,Z 三個數值，實際收到「%2」</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: expected UP,FRONT such as +y,+z, got &quot;%2&quot;</source>
        <translation>%1：應為 UP,FRONT 形式（例如 +y,+z），實際收到「%2」</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: axes are +x, -x, +y, -y, +z or -z, got &quot;%2&quot;</source>
        <translation>%1：座標軸須為 +x、-x、+y、-y、+z 或 -z，實際收到「%2」</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the up and front axes must be perpendicular, got &quot;%2&quot;</source>
        <translation>%1：上方軸與正面軸必須互相垂直，實際收到「%2」</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: expected WIDTHxHEIGHT in millimetres such as 150x200, got &quot;%2&quot;</source>
        <translation>%1：應為以公釐為單位的 WIDTHxHEIGHT（例如 150x200），實際收到「%2」</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1: a point is X,Y in card millimetres, got &quot;%2&quot;</source>
        <translation>%1：點的格式為 X,Y（卡片座標，單位公釐），實際收到「%2」</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: a merge joins at least two points, &quot;%2&quot; has one</source>
        <translation>%1：每次合併至少需要兩個點，「%2」只有一個</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: %2 is a folder, not a file</source>
        <translation>%1：%2 是資料夾，不是檔案</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the folder %2 does not exist</source>
        <translation>%1：資料夾 %2 不存在</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+16"/>
        <source>%1: the folder %2 is not writable</source>
        <translation>%1：資料夾 %2 無法寫入</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>%1: %2 is the model itself; writing there would destroy it</source>
        <translation>%1：%2 就是模型檔案本身；寫入那裡會毀掉它</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1: %2 is a file, not a folder</source>
        <translation>%1：%2 是檔案，不是資料夾</translation>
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
        <translation>用法：origamic COMMAND [選項]
將 3D 模型轉換為紙雕立體卡片。

命令：
  segment    投影模型，並將其剪影分割為區塊（學位論文第 4.1 節）
  generate   製作剛性、可列印的紙雕立體卡片（SVG、PDF、DXF、PNG、JSON 報告）

  origamic COMMAND --help    查看命令的選項
  origamic --version         顯示版本
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>  suggest    search the light and the placement for the best cards, with a contact sheet
</source>
        <translation>  suggest    搜尋光源和擺放方式，找出最好的卡片，並產生縮圖總覽
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>  origamic --language L COMMAND ...   messages and PDF texts in L: en, zh_CN or zh_TW
</source>
        <translation>  origamic --language L COMMAND ...   以 L 語言顯示訊息與 PDF 文字：en、zh_CN 或 zh_TW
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
        <translation>origamic：--language：應為 en、zh_CN 或 zh_TW，實際為「%1」
</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>origamic: unknown command &quot;%1&quot;
</source>
        <translation>origamic：未知的命令「%1」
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
        <translation>請執行「origamic %1 --help」查看說明。
</translation>
    </message>
</context>
<context>
    <name>DocumentCommands</name>
    <message>
        <location filename="../ui/commands/DocumentCommands.cpp" line="+14"/>
        <source>Set %1 to %2</source>
        <translation>將%1設為 %2</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Move the light to (%1, %2, %3)</source>
        <translation>將光源移至 (%1, %2, %3)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Move model %1 to (%2, %3, %4) mm</source>
        <translation>將模型 %1 移至 (%2, %3, %4) mm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Turn model %1 to (%2°, %3°, %4°)</source>
        <translation>將模型 %1 旋轉至 (%2°, %3°, %4°)</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>Merge %n segments</source>
        <translation>
            <numerusform>合併 %n 個區塊</numerusform>
        </translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Import %1</source>
        <translation>匯入 %1</translation>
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
        <translation>%1：應為 %2，實際為「%3」</translation>
    </message>
    <message>
        <location line="-253"/>
        <source>%1 and %2 both name %3: each output needs a file of its own</source>
        <translation>%1 和 %2 都指向 %3：每個輸出都需要自己的檔案</translation>
    </message>
    <message>
        <location line="+159"/>
        <source>--depth-mode: expected auto, rank, longest-path or measured, got &quot;%1&quot;</source>
        <translation>--depth-mode：應為 auto、rank、longest-path 或 measured，實際收到「%1」</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Usage: origamic generate [MODEL] [options] -o card.svg [--pdf F] [--dxf F] [--png F] [--report F.json]
Makes a rigid 90-degree pop-up card from MODEL (default: the bundled bunny).

</source>
        <translation>用法：origamic generate [MODEL] [選項] -o card.svg [--pdf F] [--dxf F] [--png F] [--report F.json]
由 MODEL（預設：隨附的兔子模型）製作剛性的 90 度紙雕立體卡片。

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
        <translation>圖層與展開圖（學位論文第 4.2 節與第 5 節）：
  --depth-mode MODE     rank（學位論文的式 4.4）、longest-path（論文的式 4）、measured
                        （依模型本身的深度，以 kappa 為步長），或 auto：分別用 rank 與
                        longest-path 產生卡片，保留較好的一張（預設 auto）
  --kappa K             相鄰圖層之間的深度間距，單位 mm（kappa，即 delta-d）（預設 6）
  --epsilon E           水平連接的最大侵蝕分數，式 5.5（預設 0.6）
  --min-connection MM   連接的最小寬度，單位 mm（預設 3）
  --vertical-width MM   垂直連接的寬度 W_C，式 5.6（預設 4）
  --nu V                水平連接分數的權重，式 5.7（預設 1）
細化（先修補，後合併）：
  --max-layers N        卡片中最多 N 個圖層，用於較簡單的卡片（預設 0：不限）
  --min-layer-area MM2  小於此面積的圖層在產生展開圖前併入相鄰圖層（預設 5）
  --rerank-steps S      深度等級調整只可交換實測深度之差不超過 S 個深度間距的圖層
                        （預設 1）
  --max-refinements N   放棄之前的修補或合併輪數（預設 60）
輸出：
  -o, --output FILE     SVG 格式的展開圖（單位 mm；含切割線、山摺線、谷摺線與輪廓線圖層）
  --pdf FILE            1:1 可列印的 PDF，附比例尺與圖例
  --paper SIZE          PDF 的紙張尺寸：a4、letter 或 a5（預設 a4）
  --dxf FILE            供切割機使用的 DXF（圖層 CUT、MOUNTAIN、VALLEY、OUTLINE）
  --png FILE            預覽圖
  --report FILE         JSON 報告，包含圖層、連接、穩定性與耗時
結束狀態：0 已寫出剛性卡片，1 輸入檔案有誤，2 參數有誤，
3 無法製作剛性卡片（只寫出報告）。
</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>no output file given (-o card.svg)</source>
        <translation>未指定輸出檔案（-o card.svg）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no MODEL given: using the bundled Stanford bunny (%1)
</source>
        <translation>未指定 MODEL：使用隨附的史丹佛兔子模型（%1）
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
        <translation>警告：第 %1 組合併：%2
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>refinement: %1
</source>
        <translation>細化：%1
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stage %1: %2 ms
</source>
        <translation>階段 %1：%2 ms
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>segments: %1, layers at first: %2, layers in the card: %3, connections: %4
</source>
        <translation>區塊：%1，初始圖層：%2，卡片中的圖層：%3，連接：%4
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>layer %1: %2, %3, paper rule %4: %5
</source>
        <translation>圖層 %1：%2，%3，論文規則 %4：%5
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>not assessed</source>
        <translation>未評估</translation>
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
        <translation>剛性</translation>
    </message>
    <message>
        <location line="-281"/>
        <source>%1: &quot;%2&quot; is not a way to hold a layer (shelf, strip, rank, merge or auto)</source>
        <translation>%1：“%2”不是支撐圖層的方式（shelf、strip、rank、merge 或 auto）</translation>
    </message>
    <message>
        <location line="+110"/>
        <source>%1: cannot read %2</source>
        <translation>%1：無法讀取 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: %2 is not a suggestion written by origamic suggest</source>
        <translation>%1：%2 不是 origamic suggest 寫出的建議</translation>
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
        <translation>圖層編輯（卡片上的點，單位 mm：x 為中線右側距離，y 為地板以上高度；
可重複，依給出的順序在細化之前套用）：
  --move-layer X,Y:RANK       把 X,Y 處的圖層移到深度等級 RANK（0 = 最前）
  --delete-layer X,Y          刪除 X,Y 處的圖層；其像素併入共用邊界最長的相鄰圖層
  --remove-layer X,Y          刪除 X,Y 處的圖層，並把其像素從卡片上剪去
  --merge-layers X1,Y1:X2,Y2  把 X1,Y1 處的圖層合併到 X2,Y2 處的圖層
  --hold-layer X,Y:KIND[:ARG] 選擇支撐 X,Y 處圖層的方式：shelf:X2,Y2（立於 X2,Y2 處圖層的台階上），
                              strip[:X]（在卡片 x = X 處向下到地板的支撐條，預設取其自身的 x），
                              rank:R、merge:X2,Y2，或 auto（重新交給程式決定）
</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Suggestions (origamic suggest):
  --from-suggestion DIR       remake the card of DIR (DIR/N written by origamic suggest) from its
                              suggestion.json; options after it override its parameters
</source>
        <translation>建議（origamic suggest）：
  --from-suggestion DIR       依 DIR（origamic suggest 寫出的 DIR/N）中的 suggestion.json
                              重新產生其卡片；其後的選項覆蓋其參數
</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>read %1: %2, %3 (%4 degenerate skipped) in %5 ms
</source>
        <translation>已讀取 %1：%2，%3（略過 %4 個退化三角形），耗時 %5 ms
</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n vert(ex|ices)</source>
        <translation>
            <numerusform>%n 個頂點</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n triangle(s)</source>
        <translation>
            <numerusform>%n 個三角形</numerusform>
        </translation>
    </message>
    <message>
        <location line="+22"/>
        <source>moves</source>
        <translation>可活動</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>error: could not make a rigid card: %1
</source>
        <translation>錯誤：無法製作剛性卡片：%1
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
        <translation>已寫入 %1
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the card is rigid
</source>
        <translation>卡片為剛性
</translation>
    </message>
</context>
<context>
    <name>Holds</name>
    <message>
        <location filename="../ui/locale/HoldTexts.cpp" line="+17"/>
        <source>stands on the ground</source>
        <translation>立於地板上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stands on the ground by a strip of its own</source>
        <translation>以自身的支撐條立於地板上</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stands on the ground by a support strip hiding %1 mm² of a deeper layer</source>
        <translation>以支撐條立於地板上，遮住較深圖層 %1 mm²</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>stands on the shelf of layer %1</source>
        <translation>立於圖層 %1 的台階上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stands on the shelf of layer %1, which has no shoulder</source>
        <translation>立於圖層 %1 的台階上，該台階沒有延伸到背板的肩部</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held by its connections to rigid patches</source>
        <translation>由連接到剛性面片的連接固定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing holds it</source>
        <translation>沒有任何結構支撐它</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>has no patch on the sheet: layers in front took all of its area</source>
        <translation>在紙張上沒有面片：前方的圖層佔去了它的全部面積</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, re-ranked from %1 to %2 (depth error %3 mm)</source>
        <translation>，深度等級由 %1 調整為 %2（深度誤差 %3 mm）</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <location filename="../ui/locale/Language.cpp" line="+64"/>
        <source>ORIGAMIC_TRANSLATION_FILE: cannot load &quot;%1&quot;</source>
        <translation>ORIGAMIC_TRANSLATION_FILE：無法載入「%1」</translation>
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
        <translation>最長路徑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured depth</source>
        <translation>實測深度</translation>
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
        <translation>紙張寬度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of the flat sheet; the backdrop and the ground share it.</source>
        <translation>攤平紙張的寬度；背板與地板寬度相同。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sheet height</source>
        <translation>紙張高度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height of the flat sheet, both halves: the upper half becomes the backdrop, the lower the ground.</source>
        <translation>攤平紙張的總高度（兩半合計）：上半部成為背板，下半部成為地板。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Resolution</source>
        <translation>點陣解析度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Raster pixels per millimetre for every stage. Higher is finer and slower.</source>
        <translation>各階段每公釐的點陣像素數。數值越高越精細，也越慢。</translation>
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
        <translation>形狀</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Shading threshold k</source>
        <translation>著色門檻值 k</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 4.1: a pixel is lit when n·l ≥ k. Lower k lights more of the model.</source>
        <translation>式 4.1：當 n·l ≥ k 時像素受光。k 越低，模型受光的部分越多。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Depth offset α</source>
        <translation>深度偏移 α</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 4.2: depth is remapped to clamp(β(α − C_d), 0, 1); α shifts the range.</source>
        <translation>式 4.2：深度重新映射為 clamp(β(α − C_d), 0, 1)；α 平移其範圍。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Depth gain β</source>
        <translation>深度增益 β</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 4.2: β stretches depth differences before edge detection.</source>
        <translation>式 4.2：β 在邊緣偵測前放大深度差異。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Canny high threshold</source>
        <translation>Canny 高門檻值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges start where a step exceeds this share of the full range.</source>
        <translation>變化幅度超過全範圍的此比例時，開始一條邊緣。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Canny low threshold</source>
        <translation>Canny 低門檻值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges continue while a step exceeds this share; at most the high threshold.</source>
        <translation>變化幅度超過此比例時，邊緣繼續延伸；不得大於高門檻值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Erosion</source>
        <translation>侵蝕</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pieces that vanish under an erosion of this radius are dropped, then the rest grow back.</source>
        <translation>以此半徑侵蝕後消失的碎片會被捨棄，其餘碎片隨後恢復原狀。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Depth bands</source>
        <translation>深度分帶</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segments deeper than this are cut along lines of equal depth this far apart, so a smooth body no edge closes becomes layers; 0 keeps the thesis&apos; segments. Automatic makes the card of the thesis&apos; segments and of 6, 4, 2 and 1 mm bands and keeps the one with the most layers.</source>
        <translation>深度跨度超過此值的區塊沿相隔此距離的等深線切開，使沒有邊緣圍住的平滑形體也能分成圖層；0 保留學位論文的區塊。「自動」分別用學位論文的區塊和 6、4、2、1 mm 的深度帶做卡片，保留圖層最多的一張。</translation>
    </message>
    <message>
        <location line="-46"/>
        <location line="+54"/>
        <source>Automatic</source>
        <translation>自動</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+13"/>
        <source>Layers</source>
        <translation>圖層</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Depth quantization</source>
        <translation>深度量化</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rank: D&apos; = D_L0 + κ·i (thesis eq. 4.4). Longest path: D = D_G + kΔd along the layer graph (paper eq. 4). Measured depth: the model&apos;s own depth in steps of κ, neighbours in one step joined. Automatic makes the card with rank and with longest path and keeps the better one.</source>
        <translation>排序：D&apos; = D_L0 + κ·i（學位論文的式 4.4）。最長路徑：沿圖層圖計算 D = D_G + kΔd（論文的式 4）。實測深度：依模型本身的深度以 κ 為步長，同一步長內的相鄰圖層合併。自動：分別用排序與最長路徑產生卡片，保留較好的一張。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Depth step κ / Δd</source>
        <translation>深度間距 κ / Δd</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between neighbouring depth ranks; shrunk when the ground is too short.</source>
        <translation>相鄰深度等級之間的距離；地板太短時會自動縮小。</translation>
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
        <translation>連接</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>δ11</source>
        <translation>δ11</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.1: S_H = (1/|slope| + δ11)·δ12; keeps flat contours from scoring infinitely.</source>
        <translation>式 5.1：S_H = (1/|slope| + δ11)·δ12；避免平坦輪廓線的分數變為無限大。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>δ12</source>
        <translation>δ12</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.1: weight of the horizontal score S_H.</source>
        <translation>式 5.1：水平分數 S_H 的權重。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>δ21</source>
        <translation>δ21</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.2: S_V = (|slope| + δ21)·δ22; lets vertical contours score.</source>
        <translation>式 5.2：S_V = (|slope| + δ21)·δ22；使垂直輪廓線也能得分。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>δ22</source>
        <translation>δ22</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.2: weight of the vertical score S_V.</source>
        <translation>式 5.2：垂直分數 S_V 的權重。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Erosion limit ε</source>
        <translation>侵蝕上限 ε</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.5: a horizontal connection may eat at most ε pixels of its source layer per base pixel.</source>
        <translation>式 5.5：每個底邊像素，水平連接最多可侵蝕其來源圖層 ε 個像素。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Minimum connection width</source>
        <translation>連接的最小寬度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>§5.4: narrower connections tear; they are not placed.</source>
        <translation>§5.4：更窄的連接會撕裂，因此不予放置。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Vertical connection width W_C</source>
        <translation>垂直連接寬度 W_C</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>§5.3, eq. 5.6: width of a vertical connection&apos;s connecting part.</source>
        <translation>§5.3，式 5.6：垂直連接中連接部分的寬度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Score weight ν</source>
        <translation>分數權重 ν</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eq. 5.7: weighs horizontal against vertical connection scores.</source>
        <translation>式 5.7：水平連接分數相對於垂直連接分數的權重。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+5"/>
        <location line="+5"/>
        <location line="+5"/>
        <source>Stability</source>
        <translation>穩定性</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Minimum layer area</source>
        <translation>最小圖層面積</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layers smaller than this are unprintable slivers: the neighbour sharing the longest border takes them in before layout.</source>
        <translation>小於此面積的圖層是無法列印的碎片：在產生展開圖之前，併入共同邊界最長的相鄰圖層。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Re-ranking reach (steps of κ)</source>
        <translation>深度等級調整範圍（κ 的倍數）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A layer may be moved behind the layer it rests on, to stand on its shelf, only when their measured depths differ by at most this many depth steps.</source>
        <translation>只有當兩者實測深度之差不超過此數目的深度間距時，圖層才可以移到其所依託圖層的後方，立於其台階上。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Most layers</source>
        <translation>最多圖層數</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At most this many layers in the card, for a simpler first card; 0 means no limit.</source>
        <translation>卡片中最多的圖層數，用於製作較簡單的第一張卡片；0 表示不限。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Refinement rounds</source>
        <translation>細化輪數</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How many repair-or-merge rounds may run before the studio reports that the card cannot be made rigid.</source>
        <translation>在工作室回報無法使卡片成為剛性之前，最多可執行的修補或合併輪數。</translation>
    </message>
</context>
<context>
    <name>PrintedCard</name>
    <message>
        <location filename="../ui/locale/PrintTexts.cpp" line="+16"/>
        <source>Origamic architecture card</source>
        <translation>紙雕立體卡片</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cut</source>
        <translation>切割線</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mountain fold</source>
        <translation>山摺線</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Valley fold</source>
        <translation>谷摺線</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sheet border</source>
        <translation>紙張邊界</translation>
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
        <translation>沿實線切割，沿虛線壓痕並摺疊，打開到 90°。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How to make the card</source>
        <translation>卡片製作步驟</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open at 90°</source>
        <extracomment>Caption of the assembly page&apos;s picture of the card opened to a right angle.</extracomment>
        <translation>打開至 90°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Half open (45°)</source>
        <translation>半開（45°）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cut the solid black lines with a craft knife on a cutting mat; do not cut the dashed lines.</source>
        <translation>在切割墊上用美工刀沿黑色實線切割；虛線不要切。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Score every dashed line along a ruler with a blunt point (an empty ballpoint pen).</source>
        <translation>用鈍頭（沒有墨水的原子筆）沿直尺在每條虛線上壓痕。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fold the valley folds (blue, dashed) towards you.</source>
        <translation>將谷摺線（藍色虛線）向自己一側摺。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fold the mountain folds (red, dash-dot) away from you.</source>
        <translation>將山摺線（紅色點劃線）向遠離自己的一側摺。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open the card to 90° and press each layer into place; close it flat to keep it.</source>
        <translation>將卡片打開至 90°，把每個圖層按到位；保存時合平。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sheet %1 × %2; folded card %1 × %3.</source>
        <extracomment>%1 and %2 are the flat sheet&apos;s width and height, %3 the folded card&apos;s height, each with its unit (&quot;150 mm&quot;).</extracomment>
        <translation>紙張 %1 × %2；對摺後的卡片 %1 × %3。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper: card stock of 160–220 g/m² (about 60–80 lb cover). Thinner paper sags, thicker paper cracks along the folds.</source>
        <translation>紙張：160–220 g/m² 的卡紙（約 60–80 lb cover）。更薄的紙會下垂，更厚的紙會沿摺線開裂。</translation>
    </message>
</context>
<context>
    <name>SegmentCommand</name>
    <message>
        <location filename="../app/cli/SegmentCommand.cpp" line="+32"/>
        <source>--light: the direction must not be zero</source>
        <translation>--light：方向不能為零向量</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>Usage: origamic segment [MODEL] [options] -o segments.png [--debug-dir DIR]
Projects MODEL (default: the bundled bunny) onto the card, cuts its silhouette into segments and writes them as an image.

</source>
        <translation>用法：origamic segment [MODEL] [選項] -o segments.png [--debug-dir DIR]
將 MODEL（預設：隨附的兔子模型）投影到卡片上，把其剪影分割為區塊，並輸出為影像。

</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Output:
  -o, --output FILE     the segment image (PNG)
  --debug-dir DIR       also write every stage&apos;s image into DIR
</source>
        <translation>輸出：
  -o, --output FILE     區塊影像（PNG）
  --debug-dir DIR       同時將各階段的影像寫入 DIR
</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+2"/>
        <location line="+7"/>
        <source>error: %1
</source>
        <translation>錯誤：%1
</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>unknown option %1</source>
        <translation>未知的選項 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>only one MODEL may be given, &quot;%1&quot; is a second</source>
        <translation>只能指定一個 MODEL，「%1」是第二個</translation>
    </message>
    <message>
        <location line="+103"/>
        <source>no MODEL given: using the bundled Stanford bunny (%1)
</source>
        <translation>未指定 MODEL：使用隨附的史丹佛兔子模型（%1）
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no output file given (-o segments.png)</source>
        <translation>未指定輸出檔案（-o segments.png）</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>--canny-low (%1) must not exceed --canny-high (%2)</source>
        <translation>--canny-low（%1）不得大於 --canny-high（%2）</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>%1: &quot;%2&quot; is neither auto nor a depth in mm</source>
        <translation>%1：「%2」既不是 auto，也不是以公釐為單位的深度</translation>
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
        <translation>模型擺放：
  --orient UP,FRONT     帶正負號的模型軸：UP 成為卡片的上方，FRONT 朝向觀看者（預設 +y,+z）
  --rotate X,Y,Z        繞卡片 x、y、z 軸的額外旋轉，單位為度（預設 0,0,0）
  --scale S             每個模型單位對應的公釐數（預設：配合卡片大小）
卡片：
  --card WxH|NAME       攤平紙張的尺寸，單位公釐，或 postcard（100x148）、a6（105x148）
                        或 a5（148x210）（預設 150x200）
  --px-per-mm N         點陣解析度（預設 5）
形狀階段（學位論文第 4.1 節）：
  --light X,Y,Z         卡片空間中指向光源的方向（預設 -0.45,0.75,0.5）
  --k K                 雙階著色門檻值，n.l &gt;= k 視為受光，0..1（預設 0.5）
  --alpha A --beta B    深度重新對應 C&apos;d = clamp(B(A - Cd), 0, 1)（預設 1, 1）
  --canny-high H        Canny 高門檻值，0..1（預設 0.25）
  --canny-low L         Canny 低門檻值，0..H（預設 0.1）
  --erode PX            去除比此半徑（像素）更細的碎片（預設 3）
  --depth-band MM|auto  把深度跨度超過 MM 的區塊沿相隔 MM 的等深線切開；
                        0 保留學位論文的區塊；auto（預設）分別用學位論文的區塊
                        和 6、4、2、1 mm 的深度帶做卡片，保留最好的一張
                        （segment 把 auto 顯示為學位論文的區塊）
  --merge &quot;X,Y+X,Y&quot;     合併這些卡片座標點（mm）所在的區塊；可重複指定，
                        或用 &apos;;&apos; 分隔多組
</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>error: not enough memory to make this card: use a simplified model, a lower --px-per-mm or a smaller card
</source>
        <translation>錯誤：記憶體不足，無法製作這張卡片：請使用簡化的模型、較低的 --px-per-mm 或較小的卡片
</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>read %1: %2, %3 (%4, %5 degenerate skipped) in %6 ms
</source>
        <translation>已讀取 %1：%2，%3（%4，略過 %5 個退化三角形），耗時 %6 ms
</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n vert(ex|ices)</source>
        <translation>
            <numerusform>%n 個頂點</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n triangle(s)</source>
        <translation>
            <numerusform>%n 個三角形</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n polygon(s) triangulated</source>
        <translation>
            <numerusform>三角化 %n 個多邊形</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>projected to %1 x %2 px (%3 px/mm), silhouette %4 px, in %5 ms
</source>
        <translation>已投影為 %1 x %2 px（%3 px/mm），剪影 %4 px，耗時 %5 ms
</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>error: the model is not visible on the card; check --orient, --rotate and --scale
</source>
        <translation>錯誤：模型在卡片上不可見；請檢查 --orient、--rotate 與 --scale
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>stage %1: %2 ms
</source>
        <translation>階段 %1：%2 ms
</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>warning: merge %1: %2
</source>
        <translation>警告：第 %1 組合併：%2
</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pieces: %1, survived erosion: %2, segments: %3
</source>
        <translation>碎片：%1，侵蝕後保留：%2，區塊：%3
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>error: could not write %1
</source>
        <translation>錯誤：無法寫入 %1
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>wrote %1
</source>
        <translation>已寫入 %1
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>wrote the stage images to %1
</source>
        <translation>已將各階段的影像寫入 %1
</translation>
    </message>
</context>
<context>
    <name>StudioMain</name>
    <message>
        <location filename="../app/studio/main.cpp" line="+46"/>
        <source>Turns a 3D model into an origamic-architecture pop-up card.</source>
        <translation>將 3D 模型製作成紙雕立體卡片。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A model (OBJ, PLY, STL, OFF, glTF) or an .oaproj project.</source>
        <translation>模型檔案（OBJ、PLY、STL、OFF、glTF）或 .oaproj 專案。</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Open the file, wait until the card is made, save a picture of the window to FILE and quit.</source>
        <translation>開啟檔案，等待卡片產生完成，將視窗截圖儲存至 FILE，然後結束。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use language L for this session: en, zh_CN or zh_TW.</source>
        <translation>本次執行使用 L 語言：en、zh_CN 或 zh_TW。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>origamic-studio: --language: expected en, zh_CN or zh_TW, got &quot;%1&quot;</source>
        <translation>origamic-studio：--language：應為 en、zh_CN 或 zh_TW，實際為「%1」</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>origamic-studio: %1: %2</source>
        <translation>origamic-studio：%1：%2</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Recover unsaved work</source>
        <translation>還原未儲存的工作</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Origamic Studio did not close properly last time. Restore the work it saved automatically?</source>
        <translation>Origamic Studio 上次未正常關閉。要還原自動儲存的工作嗎？</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>origamic-studio: cannot write %1</source>
        <translation>origamic-studio：無法寫入 %1</translation>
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
        <translation>用法：origamic suggest [MODEL] [選項] -o DIR
在光源、明暗門檻值 k、模型繞垂直軸的轉動、深度模式和 kappa 中搜尋 MODEL（預設：隨附的兔子）
最好的剛性卡片，並寫出 DIR/1..N（card.svg、card.png、report.json、suggestion.json）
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
        <translation>圖層與版面：origamic generate 的選項（--depth-mode、--kappa、--epsilon……）設定搜尋的起點
及保持不變的參數。
搜尋：
  -n N                  寫出的建議數（預設 6）
  --candidates N        粗搜尋的候選數；第一個是給定的參數（預設 48）
  --full N              以完整解析度重算的最佳候選數（預設：6 和 N 中較大者）
  --coarse S            粗搜尋以 --px-per-mm 的 S 倍執行（預設 0.5）
  --max-turn DEG        模型向兩側最多轉動 DEG 度，0..30（預設 30）
  --min-distance DEG    建議之間至少相距：光源夾角 + 轉動之差 + 每單位 k 計 50
                        + 不同深度模式計 10 + 每公釐 kappa 計 2（預設 20）
  --threads N           工作執行緒數（預設：每個核心一個）
  -o, --output DIR      要寫入的目錄
結束狀態：0 已寫出建議，1 輸入檔案有誤，2 參數有誤，3 找不到剛性卡片。
</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>--merge: not with suggest, the segments change with every light</source>
        <translation>--merge：不能與 suggest 一起使用，區塊隨每個光源而變</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no output directory given (-o DIR)</source>
        <translation>未給出輸出目錄（-o DIR）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>--full (%1) must not exceed --candidates (%2)</source>
        <translation>--full（%1）不得超過 --candidates（%2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>-n (%1) must not exceed --full (%2)</source>
        <translation>-n（%1）不得超過 --full（%2）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no MODEL given: using the bundled Stanford bunny (%1)
</source>
        <translation>未指定 MODEL：使用隨附的史丹佛兔子模型（%1）
</translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>error: none of the %n candidate(s) made a rigid card</source>
        <translation>
            <numerusform>錯誤：%n 個候選都沒有做出剛性卡片</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 candidates, %2 at full resolution, in %3 s
</source>
        <translation>%1 個候選，其中 %2 個以完整解析度計算，用時 %3 s
</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>score = L + 0.5*D + 2*rho + 2*IoU + 0.5*min(w, 3 mm)/3 mm - 0.25*C/m: L layers of at least 1 % of the card, D their distinct distances, rho depth agreement, IoU silhouette IoU, w narrowest connection, C cut length; rigid cards only
</source>
        <translation>分數 = L + 0.5*D + 2*rho + 2*IoU + 0.5*min(w, 3 mm)/3 mm - 0.25*C/m：L 為占卡片至少 1 % 的圖層數，D 為其不同距離數，rho 為深度一致度，IoU 為剪影 IoU，w 為最窄的連接，C 為切割線長度；只計剛性卡片
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rank  score  layers  distances  agreement  IoU    light               k     turn  depth mode    kappa
</source>
        <translation>名次  分數   圖層    距離       一致度     IoU    光源                k     轉動  深度模式      kappa
</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>error: could not write %1
</source>
        <translation>錯誤：無法寫入 %1
</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>      generate options: %1
</source>
        <translation>      generate 選項：%1
</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%1. score %2: %n layer(s)</source>
        <translation>
            <numerusform>%1. 分數 %2：%n 個圖層</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>light %1, k %2, turn %3°</source>
        <translation>光源 %1，k %2，轉動 %3°</translation>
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
        <translation>與你自己的參數比較圖層數，雙方均為粗略階段中對區塊的一次切分（generate 會嘗試多種切分，可能保留更多圖層）：
</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>  the best candidate keeps %n layer(s), %1 more than your parameters (%2)
</source>
        <translation>
            <numerusform>  最佳候選保留 %n 個圖層，比你的參數（%2）多 %1 個
</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>  none keeps %1 more than your parameters (%2): %n candidate(s) had %3 or more layers at first, but the refinement merged layers to make each card rigid (at most %4 kept)
</source>
        <translation>
            <numerusform>  沒有候選比你的參數（%2）多 %1 個圖層：%n 個候選起初有 %3 個或更多圖層，但細化為使每張卡片剛性而合併了圖層（最多保留 %4 個）
</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>  none keeps %1 more than your parameters (%2): no candidate&apos;s segments give more than %3 layers at first (of at least 1 % of the card), so no refinement could keep more
</source>
        <translation>  沒有候選比你的參數（%2）多 %1 個圖層：沒有候選的區塊起初給出超過 %3 個圖層（每個至少佔卡片的 1 %），因此任何細化都無法保留更多
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>wrote %1 and %2
</source>
        <translation>已寫出 %1 和 %2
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
        <translation>將位於 %1 的圖層移至等級 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove layer at %1 from the card</source>
        <translation>從卡片中移除位於 %1 的圖層</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete layer at %1 into its neighbour</source>
        <translation>刪除位於 %1 的圖層（併入相鄰圖層）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge layer at %1 into layer at %2</source>
        <translation>將位於 %1 的圖層合併到位於 %2 的圖層</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand layer at %1 on the shelf of layer at %2</source>
        <translation>讓 %1 處的圖層立於 %2 處圖層的台階上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a support strip to layer at %1</source>
        <translation>為 %1 處的圖層新增支撐條</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Leave holding layer at %1 to the program</source>
        <translation>把 %1 處圖層的支撐交給程式決定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edit the layer graph</source>
        <translation>編輯圖層圖</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LayerGraphModel</name>
    <message>
        <location filename="../ui/graph/LayerGraphModel.cpp" line="+128"/>
        <source>stands on the ground</source>
        <translation>立於地板上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on a strip to the ground</source>
        <translation>立於通向地板的支撐條上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on a support strip hiding %1 mm²</source>
        <translation>立於支撐條上，遮住 %1 mm²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on layer %1&apos;s shelf</source>
        <translation>立於圖層 %1 的台階上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>held by its connections</source>
        <translation>由其連接固定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing holds it</source>
        <translation>沒有任何結構支撐它</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hidden by the layers in front</source>
        <translation>被前方的圖層遮住</translation>
    </message>
    <message>
        <location line="+147"/>
        <source>node %1</source>
        <translation>節點 %1</translation>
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
        <translation>圖層 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+75"/>
        <location line="+40"/>
        <source>There is no node %1 in the layer graph.</source>
        <translation>圖層圖中沒有節點 %1。</translation>
    </message>
    <message>
        <location line="-111"/>
        <source>%1 keeps its place: only layers move to another depth.</source>
        <translation>%1的位置固定不變：只有圖層可以移到其他深度。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rank %1 is outside 0..%2: %3 cannot go in front of the front rank or behind the deepest one.</source>
        <translation>等級 %1 超出 0..%2 的範圍：%3不能移到最前面的等級之前，也不能移到最深的等級之後。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 already stands at rank %2.</source>
        <translation>%1已位於等級 %2。</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+21"/>
        <source>%1 would share rank %2 with its neighbour %3: two neighbouring layers at one depth would be one flat sheet.</source>
        <translation>%1將與相鄰的%3同處等級 %2：同一深度上的兩個相鄰圖層會連成一整片平面。</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>%1 must stay behind %2 (rank %3), the shallower neighbour that holds it: rank %4 would invert the graph&apos;s order.</source>
        <translation>%1必須留在支撐它的較淺相鄰圖層%2（等級 %3）之後：移到等級 %4 會顛倒圖層圖的順序。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1 must stay in front of %2 (rank %3), the deeper neighbour it holds: rank %4 would invert the graph&apos;s order.</source>
        <translation>%1必須留在由它支撐的較深相鄰圖層%2（等級 %3）之前：移到等級 %4 會顛倒圖層圖的順序。</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>The ground cannot be deleted: it is the lower half of the card that every layer stands on.</source>
        <translation>地板無法刪除：它是卡片的下半部，所有圖層都立於其上。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The backdrop cannot be deleted: it is the upper half of the card that holds the layers from behind.</source>
        <translation>背板無法刪除：它是卡片的上半部，從後方支撐著各個圖層。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is the only layer: removing it would leave an empty card.</source>
        <translation>%1是唯一的圖層：移除它會留下一張空白卡片。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 touches no other layer, so there is nothing to join; remove it from the card instead.</source>
        <translation>%1沒有接觸任何其他圖層，因此無處可併入；請改為將它從卡片中移除。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 cannot be merged: only layers merge.</source>
        <translation>%1無法合併：只有圖層可以合併。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Pick two different layers to merge.</source>
        <translation>請選取兩個不同的圖層進行合併。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 and %2 are not neighbours: only layers that share a border can become one.</source>
        <translation>%1與%2不相鄰：只有具有共用邊界的圖層才能合而為一。</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>There is no layer %1 in the layer graph.</source>
        <translation>圖層圖中沒有圖層 %1。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 does not rest on %2: a layer can only stand on the shelf of a layer under its bottom edge.</source>
        <translation>%1 並不依託於 %2：圖層只能立於其底邊下方圖層的台階上。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 already stands on the ground: it needs no strip.</source>
        <translation>%1 已立於地板上，不需要支撐條。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The program already chooses what holds %1.</source>
        <translation>%1 的支撐已由程式決定。</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LayerGraphView</name>
    <message>
        <location filename="../ui/views/LayerGraphView.cpp" line="+78"/>
        <source>rule 1 · ground and backdrop</source>
        <translation>規則 1 · 地板與背板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 2 · ground or backdrop + stable</source>
        <translation>規則 2 · 地板或背板 + 穩定圖層</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 3 · two stable layers</source>
        <translation>規則 3 · 兩個穩定圖層</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no paper rule</source>
        <translation>無適用的論文規則</translation>
    </message>
    <message>
        <location line="+115"/>
        <source>Layer %1</source>
        <translation>圖層 %1</translation>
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
        <translation>%1級</translation>
    </message>
    <message numerus="yes">
        <location line="-787"/>
        <source>holds %n layer(s) from below</source>
        <translation>
            <numerusform>從下方支撐 %n 個圖層</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>holds %n layer(s) from behind</source>
        <translation>
            <numerusform>從後方支撐 %n 個圖層</numerusform>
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
        <translation>尚未評估穩定性</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rigid by the linkage</source>
        <translation>鉸鏈機構判定為剛性</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>moves, though %1</source>
        <translation>可活動，儘管符合%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not rigid · no rule holds it</source>
        <translation>非剛性 · 不符合任何規則</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 (your choice)</source>
        <translation>%1（你的選擇）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (your choice did not hold)</source>
        <translation>%1（你的選擇未能支撐住）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>in card layer %1</source>
        <translation>屬於卡片圖層 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>in card layer %1, %2</source>
        <translation>在卡片圖層 %1 中，%2</translation>
    </message>
    <message>
        <location line="+186"/>
        <source>Zoom in</source>
        <translation>放大</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom out</source>
        <translation>縮小</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit all</source>
        <translation>全部符合視圖</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit selection</source>
        <translation>符合所選內容</translation>
    </message>
    <message>
        <location line="+202"/>
        <source>%1 → %2: shared border %3 px</source>
        <translation>%1 → %2：共用邊界 %3 px</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Ground: the card&apos;s lower half, lying flat; layers that reach it stand on it.</source>
        <translation>地板：卡片的下半部，平放；接觸到它的圖層立於其上。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Backdrop: the card&apos;s upper half, standing; every layer is in front of it.</source>
        <translation>背板：卡片的上半部，直立；所有圖層都在它的前方。</translation>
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
        <translation>面積 %1</translation>
    </message>
    <message>
        <location line="+445"/>
        <source>Layer %1: %2 in front of the backdrop (rank %3 of %4), area %5, mean depth %6</source>
        <translation>圖層 %1：位於背板前方 %2（等級 %3，共 %4 級），面積 %5，平均深度 %6</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>
Stability not assessed.</source>
        <translation>
尚未評估穩定性。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Rigid: %1</source>
        <translation>
剛性：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Not rigid: %1</source>
        <translation>
非剛性：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Stable by the paper&apos;s %1</source>
        <translation>
依論文規則判定為穩定：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
None of the paper&apos;s three rules makes it stable</source>
        <translation>
論文的三條規則都無法使它穩定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
Before the refinement it was not rigid: %1</source>
        <translation>
細化之前它不剛性：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>standing on %1&apos;s shelf</source>
        <translation>立於%1的台階上</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a support strip at its own x</source>
        <translation>在其自身 x 處的支撐條</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Forecast on this card: neither a shelf under it nor a strip would hold it by itself.</source>
        <translation>
在此卡片上的預測：它下方的台階與支撐條都無法單獨支撐它。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Forecast on this card, these would hold it: %1</source>
        <translation>
在此卡片上的預測，以下修補可以支撐它：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>
The refinement made it part of the card&apos;s layer %1.</source>
        <translation>
細化後，它成為卡片圖層 %1 的一部分。</translation>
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
你為它選擇了台階，卡片已依此產生。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
You chose a shelf for it, but the card does not hold it that way.</source>
        <translation>
你為它選擇了台階，但卡片並未以這種方式支撐它。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
You chose a support strip for it; the card is built so.</source>
        <translation>
你為它選擇了支撐條，卡片已依此產生。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
You chose a support strip for it, but the card does not hold it that way.</source>
        <translation>
你為它選擇了支撐條，但卡片並未以這種方式支撐它。</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>At rank %1 %2 would stay rigid (judged on the last layout).</source>
        <translation>在深度等級 %1，%2 將保持剛性（依上一次的版面判斷）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At rank %1 %2 would move: the refinement would have to repair or merge it.</source>
        <translation>在深度等級 %1，%2 會移動：細化將不得不修補或合併它。</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Hold this layer</source>
        <translation>支撐此圖層</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 (would hold it)</source>
        <translation>%1（可以支撐它）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 (would not hold it)</source>
        <translation>%1（無法支撐它）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stand on %1&apos;s shelf</source>
        <translation>立於%1的台階上</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Puts this layer behind %1 and lays out %1&apos;s top connection as a shelf that runs back to the backdrop beside it.</source>
        <translation>把此圖層放到%1後方，並把%1的頂部連接排成一個台階，在其旁邊一直延伸到背板。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stand on a shelf (no layer under it)</source>
        <translation>立於台階上（其下方沒有圖層）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add a support strip here</source>
        <translation>在此新增支撐條</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (no column for it)</source>
        <translation>%1（沒有可用的欄）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A narrow strip at this layer&apos;s distance from its bottom edge down to the ground, in front of whatever is deeper.</source>
        <translation>一條與此圖層同距離的窄條，從其底邊向下直到地板，位於所有較深部分的前面。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge into</source>
        <translation>合併到</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The two layers become one.</source>
        <translation>兩個圖層合為一個。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Leave it to the program</source>
        <translation>交給程式決定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drops your choice of what holds this layer and your move of its rank.</source>
        <translation>撤銷你對此圖層支撐方式的選擇以及對其深度等級的移動。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Select one layer to delete.</source>
        <translation>請選取一個要刪除的圖層。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Select two neighbouring layers (Ctrl+click) to merge them.</source>
        <translation>請選取兩個相鄰的圖層（Ctrl+按一下）以合併。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Delete layer</source>
        <translation>刪除圖層</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Remove layer from card</source>
        <translation>從卡片中移除圖層</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merge layers</source>
        <translation>合併圖層</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Merge layers (select two)</source>
        <translation>合併圖層（請選取兩個）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Move to rank</source>
        <translation>移至等級</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rank %1 (%2)</source>
        <translation>等級 %1（%2）</translation>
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
        <translation>等級 %1</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LayoutView</name>
    <message>
        <location filename="../ui/views/LayoutView.cpp" line="+365"/>
        <source>rule 1 (ground and backdrop)</source>
        <translation>規則 1（地板與背板）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 2 (ground or backdrop, and a stable layer)</source>
        <translation>規則 2（地板或背板，加上一個穩定圖層）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rule 3 (two stable layers)</source>
        <translation>規則 3（兩個穩定圖層）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none of the three rules</source>
        <translation>三條規則皆不符合</translation>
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
        <translation>（補強）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
connects layer %1 to %2</source>
        <translation>
連接圖層 %1 與%2</translation>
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
        <translation>圖層 %1</translation>
    </message>
    <message>
        <location line="-487"/>
        <source>layers %1</source>
        <translation>圖層 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Shelf of layer %1 holding layer %2</source>
        <translation>圖層 %1 的台階，支撐圖層 %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Shoulder of layer %1&apos;s shelf holding layer %2</source>
        <translation>圖層 %1 的台階的肩部，支撐圖層 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shoulder of layer %1&apos;s shelf holding layer %2: beside it the shelf folds into %3</source>
        <translation>圖層 %1 的台階的肩部，支撐圖層 %2：在它旁邊，台階摺入%3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Ground strip of layer %1, down to the ground through empty front view</source>
        <translation>圖層 %1 的落地條，穿過空白的正視區域直到地板</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>a deeper layer</source>
        <translation>一個較深的圖層</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Layer (darker: nearer the front)</source>
        <translation>圖層（顏色越深越靠前）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connection (orange weak, green strong score)</source>
        <translation>連接（橙色分數低，綠色分數高）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Layer that is not rigid</source>
        <translation>非剛性的圖層</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Selected layer and what holds it</source>
        <translation>選取的圖層及支撐它的部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: a lower layer&apos;s top, under the layer it holds</source>
        <translation>%1：下方圖層的頂部，位於它所支撐的圖層之下</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the shelf beside it, folding into the backdrop or a deeper layer</source>
        <translation>%1：它旁邊的台階，摺入背板或較深的圖層</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the layer&apos;s own paper down to the ground</source>
        <translation>%1：圖層自身的紙向下直到地板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: like a ground strip, hiding part of a deeper layer</source>
        <translation>%1：與落地條相似，但遮住較深圖層的一部分</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>Legend</source>
        <translation>圖例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show or hide what the marks and lines of the layout mean</source>
        <translation>顯示或隱藏版面中各標記和線條的含義</translation>
    </message>
    <message>
        <location line="+64"/>
        <source>Shelf</source>
        <translation>台階</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shoulder</source>
        <translation>肩部</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ground strip</source>
        <translation>落地條</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Support strip</source>
        <translation>支撐條</translation>
    </message>
    <message>
        <location line="+263"/>
        <source>Layer %1, %2 in front of the backdrop</source>
        <translation>圖層 %1，位於背板前方 %2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>score %1, width %2, %3</source>
        <translation>%3連接，分數 %1，寬度 %2</translation>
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
        <translation>圖層 %1 非剛性：%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Paper rules: %1</source>
        <translation>
論文規則：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>
Moving patches: %1</source>
        <translation>
可活動的面片：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none listed</source>
        <translation>未列出</translation>
    </message>
    <message>
        <location line="+15"/>
        <source> at v = %1</source>
        <translation>（位於 v = %1）</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>
Click to select layer %1</source>
        <translation>
按一下以選取圖層 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>ground strip of layer %1</source>
        <translation>圖層 %1 的落地條</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hides part of a deeper layer</source>
        <translation>遮住較深圖層的一部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hides part of layer %1</source>
        <translation>遮住圖層 %1 的一部分</translation>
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
        <translation>切割線</translation>
    </message>
    <message>
        <location line="-502"/>
        <source>Support strip of layer %1, hides %2 of %3</source>
        <translation>圖層 %1 的支撐條，遮住%3的 %2</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+484"/>
        <source>Mountain fold</source>
        <translation>山摺</translation>
    </message>
    <message>
        <location line="-483"/>
        <location line="+483"/>
        <source>Valley fold</source>
        <translation>谷摺</translation>
    </message>
</context>
<context>
    <name>origamic::ui::LinkageDiagram</name>
    <message>
        <location filename="../ui/views/LinkageDiagram.cpp" line="+392"/>
        <source>This layer has no patch on the sheet: there is no linkage to draw.</source>
        <translation>此圖層在紙面上沒有面片：沒有可畫的鉸鏈機構。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a layer to see its side view.</source>
        <translation>選擇一個圖層以檢視其側視圖。</translation>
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
        <translation>支撐它的鏈</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>other patches</source>
        <translation>其他面片</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>added by the repair</source>
        <translation>修補所加</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>hinge (fold)</source>
        <translation>鉸鏈（摺線）</translation>
    </message>
</context>
<context>
    <name>origamic::ui::MainWindow</name>
    <message>
        <location filename="../ui/window/MainWindow.cpp" line="+74"/>
        <source>Origamic projects (*.oaproj)</source>
        <translation>Origamic 專案 (*.oaproj)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>3D models (%1)</source>
        <translation>3D 模型 (%1)</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>&lt;b&gt;Welcome to Origamic Studio.&lt;/b&gt; The card made from the model is in the middle. Change a parameter on the right, or drag in the model view, and the card follows. Open your own model with File › Open, or drop it on the window. Once the status bar says the card is rigid, File › Export writes it for printing, cutting and folding.</source>
        <translation>&lt;b&gt;歡迎使用 Origamic Studio。&lt;/b&gt;中間是由模型產生的卡片。在右側修改參數，或在模型視圖中拖曳，卡片會隨之更新。以「檔案 › 開啟」開啟自己的模型，或把模型拖到視窗上。狀態列顯示卡片為剛性後，「檔案 › 匯出」即可寫出用於列印、切割和摺疊的檔案。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Got it</source>
        <translation>知道了</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Put this card away; it does not come back.</source>
        <translation>收起這張提示卡，之後不再顯示。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Undo</source>
        <translation>復原(&amp;U)</translation>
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
        <translation>檢視與各欄位所編輯其位置的模型。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Offset</source>
        <translation>偏移</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Moves the model after it is centred, stood on the ground and put against the backdrop: x to the right, y up, z towards the viewer.</source>
        <translation>在模型置中、立於地板並靠上背板之後再移動它：x 向右，y 向上，z 朝向觀看者。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Model &amp; light</source>
        <translation>模型與光源</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Segments</source>
        <translation>區塊</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>3D preview</source>
        <translation>3D 預覽</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Parameters</source>
        <translation>參數</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;opened&gt;</source>
        <translation>&lt;已開啟&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>History</source>
        <translation>歷程</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Suggestions</source>
        <translation>建議</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Layer graph</source>
        <translation>圖層圖</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Teaching</source>
        <translation>教學</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>&amp;File</source>
        <translation>檔案(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New Project</source>
        <translation>新增專案(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open…</source>
        <translation>開啟(&amp;O)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>最近開啟(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save</source>
        <translation>儲存(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save &amp;As…</source>
        <translation>另存新檔(&amp;A)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+521"/>
        <location line="+1"/>
        <source>Save project</source>
        <translation>儲存專案</translation>
    </message>
    <message>
        <location line="-517"/>
        <source>&amp;Import Model…</source>
        <translation>匯入模型(&amp;I)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Export</source>
        <translation>匯出(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;SVG (cutting plotters, Inkscape)…</source>
        <translation>&amp;SVG（切割繪圖機、Inkscape）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;PDF (print at 1:1)…</source>
        <translation>&amp;PDF（以 1:1 列印）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;DXF (cutting machines)…</source>
        <translation>&amp;DXF（切割機）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>P&amp;NG preview…</source>
        <translation>P&amp;NG 預覽…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Preferences…</source>
        <translation>偏好設定(&amp;P)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>結束(&amp;Q)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>編輯(&amp;E)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Merge Selected Segments</source>
        <translation>合併所選區塊(&amp;M)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Clear Segment &amp;Selection</source>
        <translation>清除區塊選取(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset All &amp;Parameters</source>
        <translation>重設所有參數(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>檢視(&amp;V)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Fit Layout</source>
        <translation>展開圖符合視窗(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit &amp;Segments</source>
        <translation>區塊符合視窗(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Light Drag &amp;Mode</source>
        <translation>拖曳光源模式(&amp;M)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>When on, dragging in the model view moves the light instead of turning the model.</source>
        <translation>開啟時，在模型檢視中拖曳會移動光源，而不是旋轉模型。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Help</source>
        <translation>說明(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Teaching Tour</source>
        <translation>教學導覽(&amp;T)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;About Origamic Studio</source>
        <translation>關於 Origamic Studio(&amp;A)</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Stopped: %1</source>
        <translation>已停止：%1</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>No model: use File › Import Model</source>
        <translation>沒有模型：請使用 檔案 › 匯入模型</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Making the card…</source>
        <translation>正在製作卡片…</translation>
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
        <translation>卡片尚非剛性，因此無法匯出。</translation>
    </message>
    <message numerus="yes">
        <location line="-375"/>
        <source>Rigid card: %n layer(s)</source>
        <translation>
            <numerusform>剛性卡片：%n 個圖層</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not rigid: %1</source>
        <translation>非剛性：%1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>projection</source>
        <translation>投影</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>all cuts tried</source>
        <translation>嘗試全部切法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shape</source>
        <translation>形狀</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>layers</source>
        <translation>圖層</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cut curves</source>
        <translation>切割曲線</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>layout</source>
        <translation>展開圖</translation>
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
        <translation>沿用投影與形狀</translation>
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
        <translation>清除最近的檔案</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Unsaved changes</source>
        <translation>未儲存的變更</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The project has changes that are not saved. Save them first?</source>
        <translation>專案有尚未儲存的變更。要先儲存嗎？</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Could not save</source>
        <translation>無法儲存</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saved %1</source>
        <translation>已儲存 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is still loading. Wait for it or cancel it, then try %2 again.</source>
        <extracomment>%1 is the file being loaded, %2 the one asked for meanwhile.</extracomment>
        <translation>%1 仍在載入。請等待載入完成或取消，然後再次嘗試%2。</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+13"/>
        <source>Loading %1…</source>
        <extracomment>%1 is the model or project file, by name in the progress dialog and by path in the status bar.</extracomment>
        <translation>正在載入 %1…</translation>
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
        <translation>已取消載入 %1；沒有任何變更</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: not enough memory to load this model; simplify the mesh or close other programs</source>
        <extracomment>%1 is the file&apos;s path.</extracomment>
        <translation>%1：記憶體不足，無法載入此模型；請簡化網格或關閉其他程式</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Could not open</source>
        <translation>無法開啟</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Opened %1</source>
        <translation>已開啟 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not import</source>
        <translation>無法匯入</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Projects and models (*.oaproj %1);;%2;;%3</source>
        <translation>專案與模型 (*.oaproj %1);;%2;;%3</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The card is still being made; export it once the status bar no longer says it is updating.</source>
        <translation>卡片仍在製作中；請等狀態列不再顯示「正在更新」後再匯出。</translation>
    </message>
    <message>
        <location line="-81"/>
        <location line="+45"/>
        <location line="+1"/>
        <source>Open</source>
        <translation>開啟</translation>
    </message>
    <message>
        <location line="-24"/>
        <location line="+34"/>
        <location line="+1"/>
        <source>Import model</source>
        <translation>匯入模型</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 files (*.%2)</source>
        <translation>%1 檔案 (*.%2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export %1</source>
        <translation>匯出 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+4"/>
        <location line="+15"/>
        <location line="+4"/>
        <source>Could not export</source>
        <translation>無法匯出</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>%1: unknown export type; use .svg, .pdf, .dxf or .png</source>
        <translation>%1：未知的匯出類型；請使用 .svg、.pdf、.dxf 或 .png</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Exported %1</source>
        <translation>已匯出 %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Autosave failed: %1</source>
        <translation>自動儲存失敗：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Autosaved</source>
        <translation>已自動儲存</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Restored unsaved work from %1</source>
        <translation>已從 %1 還原未儲存的工作</translation>
    </message>
    <message>
        <location line="+81"/>
        <source>Preferences</source>
        <translation>偏好設定</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>System language</source>
        <translation>系統語言</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Language</source>
        <translation>語言</translation>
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
        <translation>PDF 紙張</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>As the system&apos;s region (%1)</source>
        <extracomment>%1 is the unit the system&apos;s region measures in, &quot;mm&quot; or &quot;in&quot;.</extracomment>
        <translation>依系統地區（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Millimetres</source>
        <translation>公釐</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inches</source>
        <translation>英吋</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lengths in</source>
        <translation>長度單位</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Off</source>
        <translation>關閉</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Autosave every</source>
        <translation>自動儲存間隔</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>About Origamic Studio</source>
        <translation>關於 Origamic Studio</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Origamic Studio %1&lt;/b&gt;&lt;p&gt;Turns a 3D model into an origamic-architecture pop-up card: one sheet, cut and folded, that stands up as a layered relief when opened at 90°.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Origamic Studio %1&lt;/b&gt;&lt;p&gt;將 3D 模型製作成紙雕立體卡片：一張紙經切割與摺疊，打開到 90° 時立起成為分層的浮雕。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>origamic::ui::ModelLightView</name>
    <message>
        <location filename="../ui/views/ModelLightView.cpp" line="+634"/>
        <source>Drag to rotate the model. Shift+drag, or drag the sun, to move the light.</source>
        <translation>拖曳可旋轉模型。按住 Shift 拖曳，或拖曳太陽圖示，可移動光源。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Model rotation</source>
        <translation>模型旋轉</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About X:</source>
        <translation>繞 X 軸：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>About Y:</source>
        <translation>繞 Y 軸：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>About Z:</source>
        <translation>繞 Z 軸：</translation>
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
        <translation>拖曳時移動光源</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Shading</source>
        <translation>著色</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A surface is lit where n·l ≥ k.</source>
        <translation>當 n·l ≥ k 時，表面受光。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Threshold k:</source>
        <translation>門檻值 k：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Drag: rotate the model
Right-drag: move the model
Wheel: move it nearer or farther (Shift: finer)
Shift+drag or drag the sun: move the light</source>
        <translation>拖曳：旋轉模型
按右鍵拖曳：移動模型
滾輪：把模型移近或移遠（按住 Shift：更精細）
Shift+拖曳或拖曳太陽圖示：移動光源</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Drawn simplified: %1 of its %2 triangles. The card is made from all of them.</source>
        <translation>簡化顯示：共 %2 個三角形，顯示其中 %1 個。卡片用全部三角形製作。</translation>
    </message>
</context>
<context>
    <name>origamic::ui::ParametersPanel</name>
    <message>
        <location filename="../ui/views/ParametersPanel.cpp" line="+139"/>
        <source>Reset to the default, %1</source>
        <translation>重設為預設值 %1</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Reset all to defaults</source>
        <translation>全部重設為預設值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set every parameter above back to its default value (one undo step each).</source>
        <translation>將上方所有參數還原為預設值（每個參數一個復原步驟）。</translation>
    </message>
</context>
<context>
    <name>origamic::ui::PipelineRunner</name>
    <message>
        <location filename="../ui/document/PipelineRunner.cpp" line="+180"/>
        <source>not enough memory to make this card: use a simplified model, a lower resolution or a smaller card</source>
        <translation>記憶體不足，無法製作這張卡片：請使用簡化的模型、較低的解析度或較小的卡片</translation>
    </message>
</context>
<context>
    <name>origamic::ui::PopupPreview</name>
    <message>
        <location filename="../ui/views/PopupPreview.cpp" line="+500"/>
        <source>Drag to orbit, scroll to zoom.</source>
        <translation>拖曳可環繞旋轉視角，捲動滾輪可縮放。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>0°: closed flat; 90°: the working pose; 180°: flat open</source>
        <translation>0°：完全闔上；90°：正常展示的角度；180°：完全攤平</translation>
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
        <translation>反覆打開與闔上卡片</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Opening:</source>
        <translation>打開角度：</translation>
    </message>
    <message>
        <location line="+166"/>
        <source>Pause</source>
        <translation>暫停</translation>
    </message>
</context>
<context>
    <name>origamic::ui::SegmentCanvas</name>
    <message>
        <location filename="../ui/views/SegmentCanvas.cpp" line="+36"/>
        <source>Click a segment to select it, shift-click a neighbour to add it, M merges, Esc clears.</source>
        <translation>按一下區塊即可選取，按住 Shift 按一下相鄰區塊可加入選取，按 M 合併，按 Esc 清除選取。</translation>
    </message>
    <message>
        <location line="+155"/>
        <source>Select at least two neighbouring segments to merge.</source>
        <translation>請至少選取兩個相鄰的區塊再合併。</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>No segments yet: generate a card first.</source>
        <translation>尚無區塊：請先產生卡片。</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Segment %1 does not touch the selection; only neighbours can be merged.</source>
        <translation>區塊 %1 與所選區塊不相鄰；只能合併相鄰的區塊。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Segment %1: depth %2, %3 px (%4)</source>
        <translation>區塊 %1：深度 %2，%3 px（%4）</translation>
    </message>
</context>
<context>
    <name>origamic::ui::SuggestionsPanel</name>
    <message>
        <location filename="../ui/views/SuggestionsPanel.cpp" line="+70"/>
        <source>Suggest</source>
        <translation>搜尋建議</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Search the light, k, a turn of the model, the depth mode and κ for the best rigid cards.</source>
        <translation>在光源、k、模型轉動、深度模式和 κ 中搜尋最好的剛性卡片。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Click a suggestion to apply its parameters (one undo step).</source>
        <translation>點擊一個建議即套用其參數（一步復原）。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Searching…</source>
        <translation>正在搜尋…</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>score %1</source>
        <translation>分數 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>light %1,%2,%3, k %4, turn %5°</source>
        <translation>光源 %1,%2,%3，k %4，轉動 %5°</translation>
    </message>
    <message numerus="yes">
        <location line="+20"/>
        <source>Cancelled: %n card(s) found.</source>
        <translation>
            <numerusform>已取消：找到 %n 張卡片。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n suggestion(s), best first.</source>
        <translation>
            <numerusform>%n 個建議，最好的在前。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+27"/>
        <source>Current card: score %1, %n layer(s)</source>
        <translation>
            <numerusform>目前卡片：分數 %1，%n 個圖層</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Current card: not rigid</source>
        <translation>目前卡片：非剛性</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Apply suggestion %1</source>
        <translation>套用建議 %1</translation>
    </message>
</context>
<context>
    <name>origamic::ui::TeachingPanel</name>
    <message>
        <location filename="../ui/views/TeachingPanel.cpp" line="+208"/>
        <source>Rule 1: connected with both the ground and the backdrop.</source>
        <translation>規則 1：同時與地板和背板相連。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rule 2: connected with the ground or the backdrop, and with a stable layer.</source>
        <translation>規則 2：與地板或背板相連，並且與一個穩定圖層相連。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rule 3: connected with at least two different stable layers.</source>
        <translation>規則 3：至少與兩個不同的穩定圖層相連。</translation>
    </message>
    <message>
        <location line="+145"/>
        <source>Why this layer stands</source>
        <translation>這個圖層為什麼能立起來</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Connection</source>
        <translation>連接</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Kind</source>
        <translation>類型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Score</source>
        <translation>分數</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Width</source>
        <translation>寬度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Joins</source>
        <translation>連接對象</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No connection touches it: nothing of it is glued to another layer or the backdrop.</source>
        <translation>沒有任何連接觸及它：它的任何部分都沒有與其他圖層或背板相連。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Show motion</source>
        <translation>顯示運動</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Animate the patches that still move in the 3D preview</source>
        <translation>在 3D 預覽中以動畫顯示仍可活動的面片</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>How the card was made</source>
        <translation>卡片是怎麼做成的</translation>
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
        <translation>在圖層圖中選取一個圖層，即可查看是什麼支撐著它。</translation>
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
        <translation>圖層 %1</translation>
    </message>
    <message>
        <location line="+448"/>
        <source>to %1</source>
        <translation>連至%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>from %1</source>
        <translation>來自%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (reinforcement)</source>
        <translation>（補強）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The card&apos;s stability has not been assessed.</source>
        <translation>尚未評估卡片的穩定性。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stable by rule %1.</source>
        <translation>依規則 %1 判定為穩定。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The stability report says: %1.</source>
        <translation>穩定性報告：%1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stands on the ground</source>
        <translation>立於地板上</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>does not reach the ground</source>
        <translation>沒有接觸到地板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reaches the backdrop</source>
        <translation>接觸到背板</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>has no connection to the backdrop</source>
        <translation>與背板沒有連接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>is connected with no stable layer</source>
        <translation>沒有與任何穩定圖層相連</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>is connected with only one stable layer</source>
        <translation>只與一個穩定圖層相連</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>is connected with %n stable layer(s)</source>
        <translation>
            <numerusform>與 %n 個穩定圖層相連</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>The physical test disagrees: rule %1 calls it stable, yet patch(es) %2 can move.</source>
        <translation>
            <numerusform>物理檢驗的結論不同：規則 %1 判定它穩定，但面片 %2 仍可活動。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>The physical test agrees: patch(es) %1 can move.</source>
        <translation>
            <numerusform>物理檢驗的結論一致：面片 %1 可以活動。</numerusform>
        </translation>
    </message>
    <message>
        <location line="-14"/>
        <source>None of the three rules applies: it %1, %2, and %3.</source>
        <translation>三條規則皆不適用：它%1，%2，並且%3。</translation>
    </message>
    <message>
        <location line="-561"/>
        <source>the fixed ground</source>
        <translation>固定的地板</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the rigid shelf</source>
        <translation>剛性的台階</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the fixed backdrop</source>
        <translation>固定的背板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>layer %1, which is rigid</source>
        <translation>剛性的圖層 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pinned at its foot to %1 and, through its connection at h = %2, to %3, the layer and that connection form a triangle: it is rigid.</source>
        <translation>它的底部鉸接於%1，並透過 h = %2 處的連接鉸接於%3，圖層與該連接構成三角形：它是剛性的。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Layer %1 stands on the ground where the model does.</source>
        <translation>圖層 %1 在模型著地之處立於地板上。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Layer %1 does not reach the ground in the model, so it was given a strip of its own at its distance d = %2, down to the ground through empty front view: the strip hides nothing.</source>
        <translation>圖層 %1 在模型中不觸及地板，因此為它加了一條自身的支撐條，位於其距離 d = %2，穿過空白的正視區域向下直到地板：該支撐條不遮擋任何東西。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Layer %1 does not reach the ground in the model, so a support strip at its own distance d = %2 runs down to the ground in front of a deeper layer, hiding %3 of it.</source>
        <translation>圖層 %1 在模型中不觸及地板，因此一條位於其自身距離 d = %2 的支撐條在較深圖層的前面向下直到地板，遮住了該圖層的 %3。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Layer %1 stands on the shelf of layer %2 at h = %3, but that shelf has no shoulder: pinned only to layer %2, it swings, and the stack is a two-step staircase with two degrees of freedom.</source>
        <translation>圖層 %1 立於圖層 %2 在 h = %3 處的台階上，但該台階沒有肩部：它只鉸接於圖層 %2，會擺動，這一疊是有兩個自由度的兩級階梯。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Layer %1 stands on the shelf of layer %2: the top connection of layer %2 at h = %3, which beside layer %1 also folds into %4, the shoulder. Pinned to two rigid verticals at different distances (d = %5 and d = %6), the shelf is rigid, and layer %1 stands on its fold.</source>
        <translation>圖層 %1 立於圖層 %2 的台階上：即圖層 %2 在 h = %3 處的頂部連接，它在圖層 %1 旁邊還摺入%4，即肩部。該台階鉸接於兩個距離不同（d = %5 和 d = %6）的剛性豎直面，因此是剛性的，圖層 %1 立於其摺線上。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Layer %1 stands on the shelf of layer %2 at h = %3, which beside it also folds into the backdrop or another layer, the shoulder: pinned to two rigid verticals at different distances, the shelf is rigid, and layer %1 stands on its fold.</source>
        <translation>圖層 %1 立於圖層 %2 在 h = %3 處的台階上，該台階在它旁邊還摺入背板或另一圖層，即肩部：鉸接於兩個距離不同的剛性豎直面，台階是剛性的，圖層 %1 立於其摺線上。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Layer %1 reaches neither the ground nor a shelf: only its connections to rigid patches hold it, and the linkage test finds no motion.</source>
        <translation>圖層 %1 既不觸及地板也不立於台階上：只有它與剛性面片的連接支撐它，鉸鏈機構檢驗沒有發現運動。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nothing holds layer %1: it does not reach the ground, stands on no shelf with a shoulder, and its connections, all horizontal at 90°, let it slide up and down. The card is not rigid.</source>
        <translation>沒有東西支撐圖層 %1：它不觸及地板，也不立於帶肩部的台階上，而它的連接在 90° 時全是水平的，使它可以上下滑動。卡片不是剛性的。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Layer %1 has no patch on the sheet: layers in front took all of its area, so there is nothing to hold.</source>
        <translation>圖層 %1 在紙面上沒有面片：前面的圖層佔去了它的全部面積，因此沒有需要支撐的部分。</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+2"/>
        <source>The linkage test finds no motion: it is rigid.</source>
        <translation>鉸鏈機構檢驗沒有發現運動：它是剛性的。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Yet the linkage test finds that it still moves.</source>
        <translation>但鉸鏈機構檢驗發現它仍會移動。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>To stand where it does it was re-ranked from %1 to %2, %3 from its measured depth.</source>
        <translation>為了立在現在的位置，它的等級從 %1 調整為 %2，與實測深度相差 %3。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>You chose this.</source>
        <translation>這是你的選擇。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>its top cannot be made straight at any height of B (§5.2)</source>
        <translation>在 B 的任何高度上，它的頂邊都無法拉直（§5.2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>it would erode the layer by Δ = %1, more than ε = %2, at every height of B (eq. 5.5)</source>
        <translation>在 B 的每個高度上，它對圖層的侵蝕 Δ = %1，都超過 ε = %2（式 5.5）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>its border has no rows</source>
        <translation>它的邊界沒有任何像素列</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the border is %1 high, and the ensuring, connecting and eroding parts need %2 (§5.3)</source>
        <translation>邊界高 %1，而保證部分、連接部分和侵蝕部分共需 %2（§5.3）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>its strip would leave the card</source>
        <translation>它的紙條會超出卡片</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the layer is not W_C = %1 wide under its strip (eq. 5.6)</source>
        <translation>圖層在紙條下方不足 W_C = %1 寬（式 5.6）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the deeper layer does not reach above its strip</source>
        <translation>較深的圖層沒有延伸到紙條上方</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>it is %1 wide, narrower than the narrowest connection, %2 (§5.4)</source>
        <translation>它寬 %1，比最窄連接寬度 %2 還窄（§5.4）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>its place on the sheet belongs to another layer or connection (rule 1, §5.2)</source>
        <translation>它在紙張上的位置已屬於另一個圖層或連接（規則 1，§5.2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>it would cut layer %1 into pieces (rule 2, §5.2)</source>
        <translation>它會把圖層 %1 切成碎塊（規則 2，§5.2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>narrowed to fit, it would erode Δ = %1, more than ε = %2 (eq. 5.5)</source>
        <translation>收窄到放得下之後，它的侵蝕 Δ = %1，超過 ε = %2（式 5.5）</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Erosion Δ</source>
        <translation>侵蝕 Δ</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>The layer seen from the side: bars are patches, circles the folds that hinge them</source>
        <translation>從側面看此圖層：桿是面片，圓圈是铰接它們的摺線</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Motion before repair</source>
        <translation>修補前的運動</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play in the side view how the layer moves without its repair</source>
        <translation>在側視圖中播放此圖層未經修補時如何運動</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Motion after repair</source>
        <translation>修補後的運動</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play in the side view how the layer moves in the finished card</source>
        <translation>在側視圖中播放此圖層在成品卡片中如何運動</translation>
    </message>
    <message>
        <location line="+204"/>
        <source>None of its pixels made it into the card, so no layer of the card holds them.</source>
        <translation>它的像素都沒有進入卡片，因此卡片中沒有圖層支撐它們。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Its connection %1, with %2 at h = %3, erodes Δ = %4, beyond the thesis&apos; limit ε = %5 (eq. 5.5): the thesis would refuse it, but no connection within ε could hold the layer, and the card must stand first.</source>
        <translation>它的連接 %1（與%2相連，位於 h = %3）的侵蝕 Δ = %4，超出學位論文的上限 ε = %5（式 5.5）：學位論文會拒絕它，但 ε 以內沒有能撐住這個圖層的連接，而卡片首先必須立得住。</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>It needed no repair: nothing moves, before or after.</source>
        <translation>它不需要修補：修補前後都沒有運動。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Nothing was repaired for it, and it moves as drawn: %n bar(s) of this side view are free.</source>
        <translation>
            <numerusform>沒有為它做任何修補，它依圖示運動：此側視圖中有 %n 根桿是自由的。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Nothing moves without its repair either: other parts of the card hold it.</source>
        <translation>即使沒有它的修補也沒有運動：卡片的其他部分支撐著它。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Without its repair it moves as drawn: %n bar(s) of this side view are free.</source>
        <translation>
            <numerusform>沒有它的修補時，它依圖示運動：此側視圖中有 %n 根桿是自由的。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>In the first layout, before any repair, it was rigid.</source>
        <translation>在最初的版面中，任何修補之前，它就是剛性的。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>In the first layout, before any repair, %n of its patch(es) moved.</source>
        <translation>
            <numerusform>在最初的版面中，任何修補之前，它有 %n 個面片會移動。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Rigid: nothing moves.</source>
        <translation>剛性：沒有運動。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In the finished card it still moves, as drawn; Show motion plays it in the 3D preview.</source>
        <translation>在成品卡片中它仍依圖示運動；“顯示運動”會在三維預覽中播放。</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Layer %1 — %2 in front of the backdrop, rank %3</source>
        <translation>圖層 %1 — 位於背板前方 %2，等級 %3</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1 &gt; ε</source>
        <translation>%1 &gt; ε</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>The physical test agrees: the hinge linkage holds every patch of it.</source>
        <translation>物理檢驗的結論一致：鉸鏈機構固定住了它的每一個面片。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The physical test disagrees: the hinge linkage holds it although no rule applies.</source>
        <translation>物理檢驗的結論不同：雖然沒有規則適用，鉸鏈機構仍然固定住了它。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>In the card it is part of layer %1: %2.</source>
        <translation>在卡片中它屬於圖層 %1：%2。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>A horizontal connection to %1 at x = %2: %3</source>
        <translation>連至%1、位於 x = %2 的水平連接：%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A vertical connection to %1 at x = %2: %3</source>
        <translation>連至%1、位於 x = %2 的垂直連接：%3</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>and %n more</source>
        <translation>
            <numerusform>另有 %n 個</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connections tried from it and not placed:</source>
        <translation>從它出發嘗試過但未放置的連接：</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Shading</source>
        <translation>著色</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edges</source>
        <translation>邊緣</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pieces</source>
        <translation>碎片</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segments</source>
        <translation>區塊</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layers</source>
        <translation>圖層</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Layout</source>
        <translation>展開圖</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connections</source>
        <translation>連接</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stable card</source>
        <translation>穩定的卡片</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Bi-level shading (eq. 4.1) marks a pixel lit when its surface turns towards the light by more than k, so lit and dark regions outline the animal&apos;s parts.</source>
        <translation>雙階著色（式 4.1）：表面朝向光源的程度超過 k 的像素標為亮，其餘標為暗，亮區與暗區就此勾勒出動物身體的各個部位。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Canny runs twice, on the shading (orange) and on the remapped depth of eq. 4.2 (blue), finding both creases of form and steps in depth.</source>
        <translation>Canny 邊緣偵測執行兩次：一次在著色圖上（橘色），一次在依式 4.2 重新映射的深度上（藍色），既找出形體的轉折，也找出深度的落差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The edges cut the silhouette into pieces: each colour is one connected region that no edge crosses.</source>
        <translation>邊緣把剪影分割成碎片：每種顏色是一塊連通區域，中間沒有任何邊緣穿過。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pieces that vanish under a small erosion are dropped and the rest grow until they fill the silhouette, giving the segments the user may merge.</source>
        <translation>稍加侵蝕就消失的碎片會被捨棄，其餘碎片向外擴張直到填滿剪影，得到的就是使用者可以再合併的區塊。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Each segment becomes a layer at its mean depth (eq. 4.3), quantized into depth ranks: warm layers stand in front, cool ones near the backdrop.</source>
        <translation>每個區塊依其平均深度（式 4.3）成為一個圖層，再量化到若干深度等級：暖色的圖層在前方，冷色的圖層靠近背板。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Each layer goes onto the sheet at its distance d in front of the backdrop, so that its folds lie on the lines v = h − d.</source>
        <translation>每個圖層依照它在背板前方的距離 d 擺到紙張上，讓它的摺線正好落在直線 v = h − d 上。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connections scored by eqs. 5.1–5.7 and placed best first join each layer to a deeper one or the backdrop; green scores high, orange low.</source>
        <translation>連接依式 5.1–5.7 評分，從分數最高的開始放置，把每個圖層連到更深的圖層或背板上；綠色表示分數高，橘色表示分數低。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The physical test treats every fold as a hinge: green layers cannot move once the card stands at 90°, red ones still can.</source>
        <translation>物理檢驗把每條摺線都看作鉸鏈：卡片打開到 90° 後，綠色圖層固定不動，紅色圖層仍可活動。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步（共 %2 步）：%3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No card yet.</source>
        <translation>尚無卡片。</translation>
    </message>
</context>
</TS>
