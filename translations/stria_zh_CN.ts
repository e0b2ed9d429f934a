<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>stria::gui::BoardDetector</name>
    <message>
        <location filename="../app/gui/wizards/camera_board_detector.cpp" line="+97"/>
        <source>&apos;%1&apos; is not a readable image</source>
        <translation>“%1”不是可读取的图像</translation>
    </message>
</context>
<context>
    <name>stria::gui::BoardPreview</name>
    <message>
        <location filename="../app/gui/wizards/camera_board_page.cpp" line="+44"/>
        <source>Invalid board</source>
        <translation>无效的标定板</translation>
    </message>
</context>
<context>
    <name>stria::gui::BoardPrintout</name>
    <message>
        <location filename="../app/gui/wizards/board_printout.cpp" line="+71"/>
        <source>Stria calibration board %1: %2 x %3 inner corners, %4 mm squares</source>
        <translation>Stria 标定板 %1：%2 × %3 个内角点，方格边长 %4 mm</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Stria calibration board %1: %2 x %3 circles, %4 mm apart</source>
        <translation>Stria 标定板 %1：%2 × %3 个圆点，间距 %4 mm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Stria calibration board %1: asymmetric grid of %2 x %3 circles, %4 mm spacing</source>
        <translation>Stria 标定板 %1：%2 × %3 非对称圆点阵列，间距 %4 mm</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Check bar: must measure 100 mm. Print at 100 % (no &quot;fit to page&quot;).</source>
        <translation>校验标尺：实测必须为 100 mm。请按 100% 比例打印（不要选“适合页面”）。</translation>
    </message>
    <message>
        <location line="+130"/>
        <source>Print at 100 % scale; the check bar must measure 100 mm.</source>
        <translation>请按 100% 比例打印；校验标尺必须实测为 100 mm。</translation>
    </message>
</context>
<context>
    <name>stria::gui::CalibrationStatus</name>
    <message>
        <location filename="../app/gui/calibration_status.cpp" line="+18"/>
        <source>Camera: %1 px%2</source>
        <translation>相机：%1 px%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Camera: not calibrated</source>
        <translation>相机：未标定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Galvo: %1 mm%2</source>
        <translation>振镜：%1 mm%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Galvo: not calibrated</source>
        <translation>振镜：未标定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hand-eye (%1): %2 mm, %3 deg%4</source>
        <translation>手眼 (%1)：%2 mm，%3°%4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hand-eye: not calibrated</source>
        <translation>手眼：未标定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool: done%1</source>
        <translation>工具：已完成%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tool: not calibrated</source>
        <translation>工具：未标定</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Calibration file: %1</source>
        <translation>标定文件：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <translation>无</translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraBoardPage</name>
    <message>
        <location filename="../app/gui/wizards/camera_board_page.cpp" line="+16"/>
        <source>Board and session</source>
        <translation>标定板与会话</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Describe the calibration board, print it at true scale if needed, and choose the session folder the views are saved to as they are taken.</source>
        <translation>描述标定板，必要时按实际尺寸打印，并选择会话文件夹，采集的视图会随采随存到该文件夹。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration board</source>
        <translation>标定板</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Chessboard</source>
        <translation>棋盘格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circle grid</source>
        <translation>圆点阵列</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Asymmetric circle grid</source>
        <translation>非对称圆点阵列</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ChArUco board</source>
        <translation>ChArUco 标定板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type:</source>
        <translation>类型：</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Columns × rows:</source>
        <translation>列数 × 行数：</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+9"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Spacing:</source>
        <translation>间距：</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Marker:</source>
        <translation>标记：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Automatic (sector based, classic as fallback)</source>
        <translation>自动（基于扇区，经典方法作后备）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sector based only</source>
        <translation>仅基于扇区</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Classic only</source>
        <translation>仅经典方法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Detector:</source>
        <translation>检测器：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Chessboards count inner corners, circle grids circles and ChArUco boards squares (its views may show part of the board).</source>
        <translation>棋盘格计内角点，圆点阵列计圆点，ChArUco 标定板计方格（其视图可只含标定板的一部分）。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Save as PDF...</source>
        <translation>另存为 PDF...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as SVG...</source>
        <translation>另存为 SVG...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Folder:</source>
        <translation>文件夹：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Resume from session</source>
        <translation>从会话继续</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>%1: printed plate %2 × %3 mm</source>
        <translation>%1：打印板面 %2 × %3 mm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Not a usable board</source>
        <translation>不是可用的标定板</translation>
    </message>
    <message numerus="yes">
        <location line="+11"/>
        <source>Resume from session (%n view(s) on disk are listed and used)</source>
        <translation>
            <numerusform>从会话继续（列出并使用磁盘上的 %n 个视图）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Resume from session (no camera views in this folder yet)</source>
        <translation>从会话继续（此文件夹中尚无相机视图）</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Saved %1 on %2 %3</source>
        <translation>已保存 %1（%2，%3）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>portrait</source>
        <translation>纵向</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>landscape</source>
        <translation>横向</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>: larger than A3, print it at a print shop</source>
        <translation>：大于 A3，请到打印店打印</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>. Print at 100 % and check the 100 mm bar.</source>
        <translation>。请按 100% 比例打印并检查 100 mm 标尺。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Saved %1 (sized in millimetres; print at 100 %).</source>
        <translation>已保存 %1（以毫米定尺寸；请按 100% 比例打印）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Board printout saved to %1</source>
        <translation>标定板打印文件已保存到 %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Save board as PDF</source>
        <translation>将标定板保存为 PDF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save board as SVG</source>
        <translation>将标定板保存为 SVG</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SVG (*.svg)</source>
        <translation>SVG (*.svg)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Session folder</source>
        <translation>会话文件夹</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Camera calibration</source>
        <translation>相机标定</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Choose a session folder for the views.</source>
        <translation>请为视图选择会话文件夹。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No devices are connected: resume a session that has camera views.</source>
        <translation>未连接任何设备：请从包含相机视图的会话继续。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The session was taken with board %1, not %2.</source>
        <translation>该会话使用的标定板是 %1，而不是 %2。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Start over</source>
        <translation>重新开始</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>The session has %n camera view(s). Move them to %1 and start with none?</source>
        <translation>
            <numerusform>该会话已有 %n 个相机视图。将它们移到 %1 并从零开始吗？</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraCapturePage</name>
    <message>
        <location filename="../app/gui/wizards/camera_capture_page.cpp" line="+37"/>
        <source>Capture views</source>
        <translation>采集视图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the board at many positions, tilts and distances. With Auto capture on, a view is taken when the board is detected, still and new. A robot can run a pose plan. Every view is saved to the session at once.</source>
        <translation>让标定板以多种位置、倾角和距离出现在画面中。开启自动采集后，当检测到标定板、标定板静止且与已有视图有足够差异时自动采集一个视图。机器人可以执行位姿计划。每个视图都会立即保存到会话中。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Take a view now (Space)</source>
        <translation>立即采集一个视图（空格键）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Auto capture</source>
        <translation>自动采集</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Take a view whenever the board is detected, has stood still for two frames (&lt; 0.5 px) and differs enough from every captured view</source>
        <translation>每当检测到标定板、标定板已静止两帧（&lt; 0.5 px）且与每个已采集视图都有足够差异时采集一个视图</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Coverage</source>
        <translation>覆盖范围</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Robot pose plan</source>
        <translation>机器人位姿计划</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Present board (virtual rig)</source>
        <translation>展示标定板（虚拟装置）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Virtual rig only: move the robot so the board faces the camera</source>
        <translation>仅限虚拟装置：移动机器人使标定板正对相机</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> views</source>
        <translation> 个视图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Generate views</source>
        <translation>生成视图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Six small probe moves learn how the board moves in the image; then views are planned around the current pose: tilts of 15-40° about varied axes, shifts across the image and distance changes</source>
        <translation>先做六次小幅试探移动，了解标定板在图像中如何移动；再围绕当前位姿规划视图：绕不同轴倾斜 15-40°、在图像中平移以及改变距离</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Run plan</source>
        <translation>执行计划</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop robot</source>
        <translation>停止机器人</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stops the robot where it is (Esc)</source>
        <translation>让机器人停在当前位置（Esc）</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Camera: %1</source>
        <translation>相机：%1</translation>
    </message>
    <message>
        <location line="+57"/>
        <source>No camera connected: the views on disk can be solved.</source>
        <translation>未连接相机：可以对磁盘上的视图求解。</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>Board not found</source>
        <translation>未找到标定板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Board found, still</source>
        <translation>已找到标定板，静止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Board found, moving</source>
        <translation>已找到标定板，移动中</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>No camera connected.</source>
        <translation>未连接相机。</translation>
    </message>
    <message>
        <location line="+29"/>
        <location line="+1"/>
        <source>Capture failed: %1</source>
        <translation>采集失败：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 saved to %2</source>
        <translation>%1 已保存到 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Camera view %1 captured</source>
        <translation>已采集相机视图 %1</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>no board</source>
        <translation>无标定板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Robot motion</source>
        <translation>机器人运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot will move on its own (at reduced speed). Make sure nobody is inside the cell and the board is fixed to the tool. Stop robot (or Esc) stops it at once.

Allow robot motion for this wizard?</source>
        <translation>机器人将自动运动（降速）。请确保单元内无人，且标定板已固定在工具上。点击“停止机器人”（或按 Esc）可立即停止。

允许本向导控制机器人运动吗？</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The virtual robot cannot reach a pose facing the camera.</source>
        <translation>虚拟机器人无法到达正对相机的位姿。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The board is not detected now: bring it fully into view first (jog the robot, or Present board on the virtual rig).</source>
        <translation>当前未检测到标定板：请先使其完整进入视野（点动机器人，或在虚拟装置上使用“展示标定板”）。</translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraPlanRunner</name>
    <message>
        <location filename="../app/gui/wizards/camera_plan_runner.cpp" line="+30"/>
        <source>Moving the robot</source>
        <translation>正在移动机器人</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No robot connected: a view plan needs one.</source>
        <translation>未连接机器人：视图计划需要机器人。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Probing: looking at the board where it is now</source>
        <translation>试探：观察标定板当前所在位置</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No robot connected.</source>
        <translation>未连接机器人。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No views planned: generate views first.</source>
        <translation>没有已规划的视图：请先生成视图。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Stopped by the user</source>
        <translation>已被用户停止</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>View %1 skipped: %2</source>
        <translation>已跳过视图 %1：%2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The robot reached its target</source>
        <translation>机器人已到达目标</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The robot did not reach its target: %1</source>
        <translation>机器人未到达目标：%1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>View %1 skipped: the board was not detected</source>
        <translation>已跳过视图 %1：未检测到标定板</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Probing: the board was not detected (it must stay fully in view)</source>
        <translation>试探：未检测到标定板（标定板必须始终完整处于视野内）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>View %1 of %2: capturing</source>
        <translation>视图 %1/%2：正在采集</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Probing: small move %1 of %2</source>
        <translation>试探：小幅移动 %1/%2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Probing: back to the start pose</source>
        <translation>试探：返回起始位姿</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>%n view(s) planned (board about %1 mm from the camera)</source>
        <translation>
            <numerusform>已规划 %n 个视图（标定板距相机约 %1 mm）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plan done: %1 view(s) captured, %2 skipped</source>
        <translation>计划完成：已采集 %1 个视图，跳过 %2 个</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>View %1 of %2: moving (tilt %3°)</source>
        <translation>视图 %1/%2：正在移动（倾斜 %3°）</translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraResultsPage</name>
    <message>
        <location filename="../app/gui/wizards/camera_results_page.cpp" line="+57"/>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Check the numbers and the per-view errors, then save the camera section into the calibration file. Click a bar to see that view.</source>
        <translation>检查各项数值和每个视图的误差，然后将相机部分保存到标定文件中。点击柱条可查看对应视图。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Camera model</source>
        <translation>相机模型</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Reprojection error per view</source>
        <translation>各视图的重投影误差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>View</source>
        <translation>视图</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+99"/>
        <location line="+1"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location line="-100"/>
        <location line="+57"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <location line="-56"/>
        <source>Click a bar to show the view.</source>
        <translation>点击柱条以显示该视图。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save to calibration file</source>
        <translation>保存到标定文件</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>No result: solve on the previous page.</source>
        <translation>没有结果：请在上一页求解。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&lt;p&gt;&lt;b&gt;RMS reprojection error: %1 px&lt;/b&gt;&lt;br&gt;Image %2 × %3 px&lt;br&gt;Views used: %4, rejected: %5&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;RMS 重投影误差：%1 px&lt;/b&gt;&lt;br&gt;图像 %2 × %3 px&lt;br&gt;使用的视图：%4，剔除：%5&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: %2&lt;br&gt;</source>
        <translation>%1：%2&lt;br&gt;</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;p&gt;Outlier views (over 3× the median RMS): %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;离群视图（超过 RMS 中位数的 3 倍）：%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;p&gt;Leave-one-out RMS: %1 px (mean over the views)&lt;/p&gt;</source>
        <translation>&lt;p&gt;留一法 RMS：%1 px（各视图的平均值）&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;p&gt;Image cells covered: %1 %&lt;/p&gt;</source>
        <translation>&lt;p&gt;已覆盖的图像单元：%1 %&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Outlier limit (3× median)</source>
        <translation>离群阈值（3 倍中位数）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Overall RMS</source>
        <translation>总体 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not saved yet. Calibration file: %1</source>
        <translation>尚未保存。标定文件：%1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&apos;%1&apos; cannot be read</source>
        <translation>无法读取“%1”</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1: RMS %2 px. Green: detected corners, cyan: reprojected by the solved model.</source>
        <translation>%1：RMS %2 px。绿色：检测到的角点，青色：按求解模型重投影的点。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Calibration file</source>
        <translation>标定文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibration (*.yaml *.yml)</source>
        <translation>标定文件 (*.yaml *.yml)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 has a camera section (solved %2, RMS %3 px). Replace it?</source>
        <translation>%1 已有相机部分（求解于 %2，RMS %3 px）。要替换吗？</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Its galvo and hand-eye sections were solved with the old camera model: solve them again afterwards.</source>
        <translation>其中的振镜和手眼部分是用旧相机模型求解的：之后请重新求解它们。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+9"/>
        <source>Save camera calibration</source>
        <translation>保存相机标定</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Saving the camera calibration failed: %1</source>
        <translation>保存相机标定失败：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Camera section saved to %1</source>
        <translation>相机部分已保存到 %1</translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraSolvePage</name>
    <message>
        <location filename="../app/gui/wizards/camera_solve_page.cpp" line="+20"/>
        <location line="+20"/>
        <source>Solve</source>
        <translation>求解</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>Detects the board in every view on disk and solves the camera model (Zhang&apos;s method): focal lengths, principal point and distortion, with standard deviations and per-view errors.</source>
        <translation>在磁盘上的每个视图中检测标定板并求解相机模型（张正友标定法）：焦距、主点和畸变，并给出标准差和各视图误差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Camera model</source>
        <translation>相机模型</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fix the aspect ratio (fx = fy)</source>
        <translation>固定纵横比（fx = fy）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No tangential distortion (p1 = p2 = 0)</source>
        <translation>无切向畸变（p1 = p2 = 0）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimate k3 (strong or wide-angle distortion)</source>
        <translation>估计 k3（强畸变或广角畸变）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Checks</source>
        <translation>检查</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Leave-one-out cross-validation (solves once per view: slower)</source>
        <translation>留一法交叉验证（每个视图求解一次：较慢）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exclude outlier views (RMS over 3× the median) and solve again</source>
        <translation>剔除离群视图（RMS 超过中位数的 3 倍）并重新求解</translation>
    </message>
    <message numerus="yes">
        <location line="+30"/>
        <source>%n view(s) in %1</source>
        <translation>
            <numerusform>%1 中有 %n 个视图</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Press Solve.</source>
        <translation>请按“求解”。</translation>
    </message>
    <message numerus="yes">
        <location line="+42"/>
        <source>Solving %n view(s)...</source>
        <translation>
            <numerusform>正在求解 %n 个视图...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Solved from %1 view(s) (%2 rejected): RMS %3 px, fx %4, fy %5 px</source>
        <translation>由 %1 个视图求解（剔除 %2 个）：RMS %3 px，fx %4，fy %5 px</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Camera calibration: %1</source>
        <translation>相机标定：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Camera calibration cancelled</source>
        <translation>相机标定已取消</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Camera calibration failed: %1</source>
        <translation>相机标定失败：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraViewList</name>
    <message>
        <location filename="../app/gui/wizards/camera_view_list.cpp" line="+20"/>
        <source>Captured views</source>
        <translation>已采集的视图</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Moves the selected views to the session&apos;s trash folder</source>
        <translation>将选中的视图移到会话的回收文件夹</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+127"/>
        <source>Undo delete</source>
        <translation>撤销删除</translation>
    </message>
    <message>
        <location line="-30"/>
        <location line="+12"/>
        <source>Delete views</source>
        <translation>删除视图</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Move %1 to %2? (Undo delete brings them back.)</source>
        <translation>将 %1 移到 %2？（“撤销删除”可恢复。）</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Moved %1 to %2</source>
        <translation>已将 %1 移到 %2</translation>
    </message>
</context>
<context>
    <name>stria::gui::CameraWizard</name>
    <message>
        <location filename="../app/gui/wizards/camera_wizard.cpp" line="+14"/>
        <source>Camera calibration</source>
        <translation>相机标定</translation>
    </message>
</context>
<context>
    <name>stria::gui::ChainPanel</name>
    <message>
        <location filename="../app/gui/chain_panel.cpp" line="+42"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Laser planes</source>
        <translation>激光平面</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hand-eye + tool</source>
        <translation>手眼 + 工具</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+95"/>
        <source>Locate</source>
        <translation>定位</translation>
    </message>
    <message>
        <location line="-94"/>
        <source>Move</source>
        <translation>移动</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>camera section</source>
        <translation>相机段</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>galvo section</source>
        <translation>振镜段</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>laser section</source>
        <translation>激光段</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>hand-eye section</source>
        <translation>手眼段</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>tool section</source>
        <translation>工具段</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not done</source>
        <translation>未完成</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stale</source>
        <translation>已过期</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Unknown provenance</source>
        <translation>来源未知</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: unknown provenance (written before Stria recorded what it was computed from)</source>
        <translation>%1：来源未知（写入时 Stria 尚未记录其计算依据）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1: the %2 was removed since it was computed</source>
        <translation>%1：计算之后%2已被删除</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: the %2 changed since it was computed (hash %3, now %4)</source>
        <translation>%1：计算之后%2已更改（哈希 %3，现为 %4）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: the %2 it was computed from is stale</source>
        <translation>%1：其计算所依据的%2已过期</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Scan...</source>
        <translation>扫描...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Move...</source>
        <translation>移动...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibrate...</source>
        <translation>标定...</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>RMS %1 px</source>
        <translation>均方根 %1 px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RMS %1 mm</source>
        <translation>均方根 %1 mm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fixed laser</source>
        <translation>固定激光器</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>galvo</source>
        <translation>振镜</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The calibration file cannot be read: %1</source>
        <translation>无法读取标定文件：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The calibration it was triangulated with is stale</source>
        <translation>三角测量所用的标定已过期</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The newest cloud is older than the calibration it needs</source>
        <translation>最新点云早于其所依赖的标定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The scan it was located in is stale</source>
        <translation>定位所用的扫描已过期</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The target is older than the newest cloud</source>
        <translation>目标早于最新点云</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Solved without a tool frame: give the board mount drawing</source>
        <translation>求解时没有工具坐标系：请提供标定板安装图</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No cloud yet</source>
        <translation>尚无点云</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No target located yet</source>
        <translation>尚未定位目标</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Moves are not recorded; the robot panel moves to the target</source>
        <translation>移动不会被记录；请在机器人面板中移动到目标</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>First step</source>
        <translation>第一步</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Needs: %1</source>
        <translation>依赖：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Needs %1 first</source>
        <translation>需先完成：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Next: </source>
        <translation>下一步：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The chain is complete.</source>
        <translation>标定链已完成。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 of %2 steps done. Next: %3</source>
        <translation>已完成 %1/%2 步。下一步：%3</translation>
    </message>
</context>
<context>
    <name>stria::gui::CoverageMeter</name>
    <message>
        <location filename="../app/gui/wizards/coverage_meter.cpp" line="+48"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <source>Size</source>
        <translation>尺寸</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Skew</source>
        <translation>倾斜</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>%n view(s), %1 % of the image cells seen</source>
        <translation>
            <numerusform>%n 个视图，已覆盖 %1 % 的图像单元</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>stria::gui::DeviceSettingsDialog</name>
    <message>
        <location filename="../app/gui/device_settings_dialog.cpp" line="+130"/>
        <source>The remembered devices did not open (%1); using the virtual rig. File &gt; Device settings... chooses others.</source>
        <translation>记住的设备无法打开（%1）；改用虚拟装置。可在“文件 &gt; 设备设置...”中选择其他设备。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>virtual rig</source>
        <translation>虚拟装置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>in use now (this device takes one client; it answers)</source>
        <translation>正在使用（该设备只接受一个客户端；它有响应）</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+131"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location line="-127"/>
        <source>OK: %1, %2 x %3</source>
        <translation>正常：%1，%2 x %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+211"/>
        <source>Galvo + laser</source>
        <translation>振镜 + 激光器</translation>
    </message>
    <message>
        <location line="-207"/>
        <source>OK: %1, range %2 .. %3 V</source>
        <translation>正常：%1，范围 %2 .. %3 V</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+271"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="-267"/>
        <source>OK: %1, %2</source>
        <translation>正常：%1，%2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Device settings</source>
        <translation>设备设置</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Opens the devices and uses them (the previous ones stay when they do not open); remembered for the next start.</source>
        <translation>打开并使用这些设备（无法打开时保留之前的设备）；下次启动时沿用。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Test connection</source>
        <translation>测试连接</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opens each device, reports what answered, and closes it again.</source>
        <translation>逐个打开设备，报告其响应，然后再关闭。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reset to virtual rig</source>
        <translation>恢复为虚拟装置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Writes these devices (ids, robot model, speed limits) to a devices file, the one &apos;stria capture --devices FILE&apos; reads.</source>
        <translation>将这些设备（设备标识、机器人型号、速度限制）写入设备文件，即 &apos;stria capture --devices FILE&apos; 读取的文件。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Load...</source>
        <translation>加载...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fills the form from a devices file; OK then opens the devices.</source>
        <translation>从设备文件填写表单；随后点击“确定”打开这些设备。</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+561"/>
        <source>In use: %1</source>
        <translation>正在使用：%1</translation>
    </message>
    <message>
        <location line="-514"/>
        <location line="+87"/>
        <location line="+70"/>
        <source>Virtual rig</source>
        <translation>虚拟装置</translation>
    </message>
    <message>
        <location line="-156"/>
        <source>Aravis (GigE Vision, USB3 Vision)</source>
        <translation>Aravis（GigE Vision、USB3 Vision）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>V4L2</source>
        <translation>V4L2</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+68"/>
        <source>Image folder</source>
        <translation>图像文件夹</translation>
    </message>
    <message>
        <location line="-67"/>
        <source>Find cameras</source>
        <translation>查找相机</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Backend</source>
        <translation>后端</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The virtual rig&apos;s camera renders the scene in process.</source>
        <translation>虚拟装置的相机在进程内渲染场景。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>device id, IP address or serial number</source>
        <translation>设备 ID、IP 地址或序列号</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Software trigger</source>
        <translation>软件触发</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free run</source>
        <translation>自由运行</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> bytes</source>
        <translation> 字节</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GigE packet size; 0 = negotiated with the camera (auto).</source>
        <translation>GigE 数据包大小；0 = 与相机协商（自动）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ask the camera to resend lost packets</source>
        <translation>请求相机重发丢失的数据包</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+12"/>
        <source>Found</source>
        <translation>已找到</translation>
    </message>
    <message>
        <location line="-11"/>
        <source>Camera id</source>
        <translation>相机 ID</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trigger</source>
        <translation>触发</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Packet size</source>
        <translation>数据包大小</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Buffers</source>
        <translation>缓冲区</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+64"/>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <location line="-55"/>
        <source>folder of images (played back in name order)</source>
        <translation>图像文件夹（按文件名顺序回放）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <location line="+30"/>
        <location line="+70"/>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="-69"/>
        <source>TCP</source>
        <translation>TCP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial</source>
        <translation>串口</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+69"/>
        <source>Connection</source>
        <translation>连接方式</translation>
    </message>
    <message>
        <location line="-60"/>
        <location line="+85"/>
        <source>Host</source>
        <translation>主机</translation>
    </message>
    <message>
        <location line="-84"/>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+7"/>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Per attempt: the request written and its reply read.</source>
        <translation>每次尝试：写入请求并读取其应答的时间。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Wait after the board acknowledges a voltage, before it counts as set.</source>
        <translation>控制板确认电压后、视为设置完成前的等待时间。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stria&apos;s limits; the range used is their overlap with the board&apos;s own range.</source>
        <translation>Stria 的限值；实际使用的范围是它与控制板自身范围的交集。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Timeout</source>
        <translation>超时</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Retries</source>
        <translation>重试次数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settle time</source>
        <translation>稳定时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Voltage range</source>
        <translation>电压范围</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Universal Robots</source>
        <translation>Universal Robots（优傲）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>controller IP address or host name</source>
        <translation>控制器 IP 地址或主机名</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>From the controller</source>
        <translation>来自控制器</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stria plans with the kinematics the controller reports (its calibrated DH table). A model chosen here is checked against them, and used only when the controller sends none (UR software before 3.6). A robot description file may be given by path.</source>
        <translation>Stria 使用控制器报告的运动学（其标定后的 DH 参数表）进行规划。此处选择的型号将与之核对，仅在控制器不发送运动学时使用（UR 软件 3.6 之前）。也可输入机器人描述文件的路径。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>RTDE port</source>
        <translation>RTDE 端口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Secondary port</source>
        <translation>辅助接口端口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot model</source>
        <translation>机器人型号</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reduced speed, at most %1 mm/s and %2 deg/s; Stria is not a safety controller: the robot&apos;s own safety system must stop it.</source>
        <translation>降速运行，最高 %1 mm/s 和 %2 °/s；Stria 不是安全控制器：必须由机器人自身的安全系统使其停止。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Max linear speed</source>
        <translation>最大线速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max joint speed</source>
        <translation>最大关节速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Limit the workspace (box in the base frame)</source>
        <translation>限制工作空间（基坐标系中的长方体）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>min</source>
        <translation>最小</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max</source>
        <translation>最大</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>The virtual rig&apos;s galvo and laser.</source>
        <translation>虚拟装置的振镜和激光器。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No galvo/laser board: no scans, no galvo calibration.</source>
        <translation>没有振镜/激光控制板：无法扫描，也无法进行振镜标定。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The virtual rig&apos;s robot.</source>
        <translation>虚拟装置的机器人。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No robot: the camera and the galvo work on their own.</source>
        <translation>没有机器人：相机和振镜单独工作。</translation>
    </message>
    <message>
        <location line="+179"/>
        <source>Looking for cameras...</source>
        <translation>正在查找相机...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>, serial %1</source>
        <translation>，序列号 %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 camera(s) found</source>
        <translation>找到 %1 台相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Camera search failed: %1</source>
        <translation>查找相机失败：%1</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Testing the connections...</source>
        <translation>正在测试连接...</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Device test: %1</source>
        <translation>设备测试：%1</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Device settings not applied: %1</source>
        <translation>设备设置未应用：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not applied (the previous devices stay in use): %1</source>
        <translation>未应用（继续使用之前的设备）：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+14"/>
        <source>Opening the devices...</source>
        <translation>正在打开设备...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Devices files (*.yaml *.yml);;All files (*)</source>
        <translation>设备文件 (*.yaml *.yml);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the devices</source>
        <translation>保存设备</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load devices</source>
        <translation>加载设备</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The devices were not saved to &apos;%1&apos;: %2</source>
        <translation>设备未保存到 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saved the devices to &apos;%1&apos;.</source>
        <translation>设备已保存到 &apos;%1&apos;。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Devices saved to &apos;%1&apos;</source>
        <translation>设备已保存到 &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The devices file &apos;%1&apos; was not loaded: %2</source>
        <translation>设备文件 &apos;%1&apos; 未加载：%2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Loaded the devices from &apos;%1&apos;; OK opens them.</source>
        <translation>已从 &apos;%1&apos; 加载设备；点击“确定”打开它们。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Device settings saved: %1</source>
        <translation>设备设置已保存：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::DevicesPanel</name>
    <message>
        <location filename="../app/gui/devices_panel.cpp" line="+29"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> us</source>
        <translation> us</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> dB</source>
        <translation> dB</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exposure</source>
        <translation>曝光</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gain</source>
        <translation>增益</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Live frame rate</source>
        <translation>实时帧率</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Galvo and laser</source>
        <translation>振镜与激光</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Laser on</source>
        <translation>激光开启</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Galvo voltage</source>
        <translation>振镜电压</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Laser power</source>
        <translation>激光功率</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Calibration board on the tool (virtual rig)</source>
        <translation>工具上的标定板（虚拟装置）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Present board to camera (virtual rig)</source>
        <translation>向相机展示标定板（虚拟装置）</translation>
    </message>
    <message>
        <location line="+108"/>
        <source>Moves the virtual robot so the board faces the camera, as an engineer would jog it before a calibration.</source>
        <translation>移动虚拟机器人使标定板正对相机，就像工程师在标定前点动机器人那样。</translation>
    </message>
    <message>
        <location line="-107"/>
        <source>Park robot out of view (virtual rig)</source>
        <translation>将机器人停放到视野外（虚拟装置）</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Settings...</source>
        <translation>设置...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose the camera, galvo/laser board and robot: the virtual rig or real devices.</source>
        <translation>选择相机、振镜/激光控制板和机器人：虚拟装置或真实设备。</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>Device setting refused</source>
        <translation>设备设置被拒绝</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+1"/>
        <location line="+1"/>
        <source>&lt;b&gt;disconnected&lt;/b&gt;</source>
        <translation>&lt;b&gt;未连接&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 - connected, %2 x %3, %4-bit</source>
        <translation>%1 - 已连接，%2 x %3，%4 位</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 - connected, range %2 .. %3 V</source>
        <translation>%1 - 已连接，范围 %2 .. %3 V</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;none&lt;/b&gt; (no galvo/laser board in the device settings)</source>
        <translation>&lt;b&gt;无&lt;/b&gt;（设备设置中没有振镜/激光控制板）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 - %2, %3</source>
        <translation>%1 - %2，%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;none&lt;/b&gt; (no robot in the device settings)</source>
        <translation>&lt;b&gt;无&lt;/b&gt;（设备设置中没有机器人）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No devices.</source>
        <translation>没有设备。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Needs the virtual robot; the robot in use is real (or none): jog it with the Robot dock.</source>
        <translation>需要虚拟机器人；当前使用的是真实机器人（或没有机器人）：请用“机器人”停靠窗口点动它。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 frames/s</source>
        <translation>%1 帧/秒</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Move the robot?</source>
        <translation>移动机器人？</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1

The robot moves at reduced speed (at most %2 mm/s). Keep the cell clear. Stop: the STOP button or Esc.</source>
        <translation>%1

机器人将降速运动（最高 %2 mm/s）。请保持单元内无人。停止：按“停止”按钮或 Esc。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Move refused</source>
        <translation>移动被拒绝</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Present board</source>
        <translation>展示标定板</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot cannot hold the board square to the camera.</source>
        <translation>机器人无法使标定板正对相机。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Present the board to the camera</source>
        <translation>向相机展示标定板</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Park robot</source>
        <translation>停放机器人</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No reachable pose out of the camera&apos;s view.</source>
        <translation>没有可到达的相机视野外位姿。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Park the robot out of the camera&apos;s view</source>
        <translation>将机器人停放到相机视野外</translation>
    </message>
</context>
<context>
    <name>stria::gui::GalvoBoardPresenter</name>
    <message>
        <location filename="../app/gui/wizards/galvo_board_presenter.cpp" line="+32"/>
        <source>Presenting the board needs the virtual rig; place the board by hand.</source>
        <translation>展示标定板需要虚拟装置；请手动放置标定板。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>board at %1 mm, tilted %2 deg</source>
        <translation>距离 %1 mm、倾斜 %2°</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Move the robot?</source>
        <translation>移动机器人？</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot will move to hold the board in front of the camera (%1) at reduced speed.
Keep the cell clear. Stop (Esc) ends the motion.

Move now?</source>
        <translation>机器人将降速移动，把标定板举到相机前（%1）。
请保持单元内无人。停止（Esc）可结束运动。

现在移动吗？</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Robot motion not confirmed; the robot did not move.</source>
        <translation>未确认机器人运动；机器人未移动。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The robot cannot reach a pose that shows the board at %1 mm.</source>
        <translation>机器人无法到达在 %1 mm 处展示标定板的位姿。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Robot move refused: %1</source>
        <translation>机器人移动被拒绝：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Galvo wizard: robot moves the %1</source>
        <translation>振镜向导：机器人将标定板移至%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Robot stopped.</source>
        <translation>机器人已停止。</translation>
    </message>
    <message>
        <location line="-51"/>
        <source>Robot: %1</source>
        <translation>机器人：%1</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Board presented: %1.</source>
        <translation>已展示标定板：%1。</translation>
    </message>
</context>
<context>
    <name>stria::gui::GalvoCapturePage</name>
    <message>
        <location filename="../app/gui/wizards/galvo_capture_page.cpp" line="+29"/>
        <source>Galvo calibration: capture board poses</source>
        <translation>振镜标定：采集标定板位姿</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hold the board still in front of the camera, fully in view, at a different distance and tilt for each pose. Each capture takes a laser-off image and one laser image per voltage; they are saved as they are taken.</source>
        <translation>将标定板静置在相机前并完整处于视野内，每个位姿采用不同的距离和倾角。每次采集拍摄一张关闭激光的图像，并在每个电压下各拍一张激光图像；图像随采随存。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Present board (virtual rig)</source>
        <translation>展示标定板（虚拟装置）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Moves the virtual robot to the next board pose (asks once)</source>
        <translation>将虚拟机器人移到下一个标定板位姿（只询问一次）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop robot</source>
        <translation>停止机器人</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Laser preview at the capture exposure</source>
        <translation>以采集曝光预览激光</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Laser on at the middle voltage, live exposure times the laser exposure factor: shows where the stripe falls and whether it saturates (red). The capture switches the laser and the exposure itself.</source>
        <translation>以中间电压开启激光，曝光为实时曝光乘以激光曝光系数：显示光条落在何处以及是否饱和（红色）。采集时会自动切换激光和曝光。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Capture pose</source>
        <translation>采集位姿</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Captured board poses (SESSION/galvo):</source>
        <translation>已采集的标定板位姿（SESSION/galvo）：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete pose (to trash)</source>
        <translation>删除位姿（移到回收文件夹）</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Live image stopped: %1</source>
        <translation>实时图像已停止：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Galvo wizard live view: %1</source>
        <translation>振镜向导实时画面：%1</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>Laser preview: %1</source>
        <translation>激光预览：%1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1: unreadable (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%1: %n laser image(s)</source>
        <translation>
            <numerusform>%1：%n 张激光图像</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, %1 to %2 V</source>
        <translation>，%1 至 %2 V</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, no laser-off image</source>
        <translation>，无关闭激光的图像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (fewer than the %1 planned)</source>
        <translation>（少于计划的 %1 张）</translation>
    </message>
    <message numerus="yes">
        <location line="+21"/>
        <source>No camera, galvo and laser connected: the %n pose folder(s) in the session can be solved, nothing new can be captured.</source>
        <translation>
            <numerusform>未连接相机、振镜和激光器：可以对会话中的 %n 个位姿文件夹求解，但无法采集新数据。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Board pose %1 of %2: place the board fully in view at a new distance and tilt%3, then &quot;Capture pose&quot;.</source>
        <translation>标定板位姿 %1/%2：将标定板完整置于视野内，采用新的距离和倾角%3，然后点击“采集位姿”。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> (on the virtual rig &quot;Present board&quot; does it)</source>
        <translation>（在虚拟装置上由“展示标定板”完成）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>All %1 board poses are captured. Capture more, or Next to solve.</source>
        <translation>全部 %1 个标定板位姿均已采集。可继续采集，或点击“下一步”求解。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Capturing needs the camera, galvo and laser and a session folder.</source>
        <translation>采集需要相机、振镜、激光器以及会话文件夹。</translation>
    </message>
    <message numerus="yes">
        <location line="+18"/>
        <source>Capturing: the galvo steps through %n voltage(s)...</source>
        <translation>
            <numerusform>正在采集：振镜依次切换 %n 个电压...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>%1 captured: laser-off image and %n laser image(s).</source>
        <translation>
            <numerusform>已采集 %1：一张关闭激光的图像和 %n 张激光图像。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Galvo wizard: %1 captured</source>
        <translation>振镜向导：已采集 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Capture cancelled: %1 keeps the %n laser image(s) taken so far (delete it if it is not wanted).</source>
        <translation>
            <numerusform>采集已取消：%1 保留了目前已拍摄的 %n 张激光图像（如不需要请删除）。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Galvo wizard: capture of %1 cancelled</source>
        <translation>振镜向导：%1 的采集已取消</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Capture failed: %1</source>
        <translation>采集失败：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Galvo wizard: capture failed: %1</source>
        <translation>振镜向导：采集失败：%1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 moved to %2</source>
        <translation>%1 已移到 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Galvo wizard: %1</source>
        <translation>振镜向导：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::GalvoResultsPage</name>
    <message>
        <location filename="../app/gui/wizards/galvo_results_page.cpp" line="+28"/>
        <source>mirror</source>
        <translation>反射镜</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paper</source>
        <translation>论文</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+125"/>
        <source>Mirror</source>
        <translation>反射镜</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Paper</source>
        <translation>论文</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>n/a (too few voltages)</source>
        <translation>不适用（电压数太少）</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Galvo calibration: results</source>
        <translation>振镜标定：结果</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check the figures, then save the galvo section into the calibration file.</source>
        <translation>检查各项数值，然后将振镜部分保存到标定文件中。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Skipped:</source>
        <translation>已跳过：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save to calibration file</source>
        <translation>保存到标定文件</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Plane RMS</source>
        <translation>平面 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle phi(U)</source>
        <translation>角度 phi(U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle residuals</source>
        <translation>角度残差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3D</source>
        <translation>3D</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saved.</source>
        <translation>已保存。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Not saved yet.</source>
        <translation>尚未保存。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No result: solve first.</source>
        <translation>没有结果：请先求解。</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Voltages</source>
        <translation>电压</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 calibrated, %2 to %3 V</source>
        <translation>已标定 %1 个，%2 至 %3 V</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Board poses used</source>
        <translation>使用的标定板位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+68"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location line="-67"/>
        <source>Held-out RMS</source>
        <translation>留出验证 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 model RMS</source>
        <translation>%1模型 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 model held-out RMS</source>
        <translation>%1模型留出验证 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Axis direction (cam)</source>
        <translation>转轴方向 (cam)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point on the axis (cam)</source>
        <translation>转轴上的点 (cam)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference voltage u0</source>
        <translation>参考电压 u0</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c0 = %1 deg</source>
        <translation>c0 = %1°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, c1 = %1 deg/V (%2 rad/V)</source>
        <translation>，c1 = %1°/V（%2 rad/V）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, c2 = %1 deg/V^2</source>
        <translation>，c2 = %1°/V^2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>phi(U) = c0 + c1 (U - u0)%1</source>
        <translation>phi(U) = c0 + c1 (U - u0)%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> + c2 (U - u0)^2</source>
        <translation> + c2 (U - u0)^2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>offset e = %1 mm, incidence beta = %2 deg (held fixed)</source>
        <translation>偏移 e = %1 mm，入射角 beta = %2°（固定）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Plane angle scatter</source>
        <translation>光平面角度离散</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 mdeg (1 sigma of the plane angles about phi(U): board-pose error and galvo repeatability together, an upper bound on the galvo&apos;s own)</source>
        <translation>%1 mdeg（各光平面角度相对 phi(U) 的 1 sigma：标定板位姿误差与振镜重复性之和，是振镜自身重复性的上限）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Solve time</source>
        <translation>求解时间</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The %1 model explains the data better: %2 %3 against %4 for the %5 model.</source>
        <translation>%1模型对数据的解释更好：%2 %3，而%5模型为 %4。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held-out RMS</source>
        <translation>留出验证 RMS</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RMS (too few voltages to hold out)</source>
        <translation>RMS（电压数太少，无法留出验证）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> The %1 model is kept because the setup asked for it.</source>
        <translation> 由于设置中指定了%1模型，因此保留该模型。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Pose %1</source>
        <translation>位姿 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Voltage: %1</source>
        <translation>电压：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image %1/%2: %3</source>
        <translation>图像 %1/%2：%3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Nothing: every pose and voltage was used.</source>
        <translation>无：所有位姿和电压均已使用。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Point-to-plane RMS per voltage</source>
        <translation>各电压下的点到平面 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+10"/>
        <location line="+19"/>
        <source>Galvo voltage</source>
        <translation>振镜电压</translation>
    </message>
    <message>
        <location line="-29"/>
        <location line="+10"/>
        <location line="+19"/>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <source>%1 model</source>
        <translation>%1模型</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Beam angle phi(U)</source>
        <translation>光束角 phi(U)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>phi</source>
        <translation>phi</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Fitted phi(U)</source>
        <translation>拟合的 phi(U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured plane per voltage</source>
        <translation>各电压下实测的平面</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Measured plane angle minus fitted phi(U)</source>
        <translation>实测平面角减去拟合的 phi(U)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+3"/>
        <source>Residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>mdeg</source>
        <translation>毫度</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Zero</source>
        <translation>零线</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Galvo calibration not saved: %1</source>
        <translation>振镜标定未保存：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>nothing to save: solve first.</source>
        <translation>没有可保存的内容：请先求解。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no calibration file chosen.</source>
        <translation>未选择标定文件。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Saved the galvo section to &apos;%1&apos;.</source>
        <translation>已将振镜部分保存到“%1”。</translation>
    </message>
</context>
<context>
    <name>stria::gui::GalvoSetupPage</name>
    <message>
        <location filename="../app/gui/wizards/galvo_setup_page.cpp" line="+29"/>
        <source>Galvo calibration: setup</source>
        <translation>振镜标定：设置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>For each board pose the wizard takes one image without the laser (the board&apos;s pose) and one laser image per galvo voltage; the laser planes and the galvo model are then fitted to the stripes on the boards (paper, section 3.1).</source>
        <translation>对每个标定板位姿，向导拍摄一张不开激光的图像（用于求标定板位姿），并在每个振镜电压下各拍一张激光图像；然后根据标定板上的光条拟合激光平面和振镜模型（论文第 3.1 节）。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Galvo voltages</source>
        <translation>振镜电压</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>count</source>
        <translation>个数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+80"/>
        <source>Present board (virtual rig)</source>
        <translation>展示标定板（虚拟装置）</translation>
    </message>
    <message>
        <location line="-79"/>
        <source>Moves the virtual robot so it holds the board in front of the camera</source>
        <translation>移动虚拟机器人，使其将标定板举在相机前</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Find stripe range</source>
        <translation>查找光条范围</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sweeps the galvo with the laser on and finds the voltages whose stripe crosses the board that is in view now</source>
        <translation>开启激光扫动振镜，找出光条穿过当前视野中标定板的电压</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Only voltages whose stripe crosses the boards count. With the board in view, &quot;Find stripe range&quot; finds them.</source>
        <translation>只有光条穿过标定板的电压才有效。标定板在视野内时，“查找光条范围”可以找到这些电压。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>At least 2; more poses at different distances and tilts make the planes more accurate</source>
        <translation>至少 2 个；在不同距离和倾角下的位姿越多，平面越精确</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Board poses</source>
        <translation>标定板位姿</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Laser images are taken at this fraction of the live exposure so the stripe never saturates</source>
        <translation>激光图像以实时曝光的此比例拍摄，使光条永不饱和</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Laser exposure factor</source>
        <translation>激光曝光系数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Galvo model</source>
        <translation>振镜模型</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper (every plane through the axis)</source>
        <translation>论文模型（所有平面都经过转轴）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mirror (mirror surface off the axis)</source>
        <translation>反射镜模型（镜面偏离转轴）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Auto (the one that predicts held-out voltages better)</source>
        <translation>自动（选择对留出电压预测更好的模型）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Quadratic angle phi(U)</source>
        <translation>二次角度 phi(U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>For a galvo whose angle is not linear in the voltage</source>
        <translation>用于角度与电压不成线性关系的振镜</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Stop robot</source>
        <translation>停止机器人</translation>
    </message>
    <message numerus="yes">
        <location line="+48"/>
        <source>%n voltage(s): %1 V</source>
        <translation>
            <numerusform>%n 个电压：%1 V</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (step %1 V)</source>
        <translation>（步长 %1 V）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>From and to are equal: choose a voltage range.</source>
        <translation>起止电压相同：请选择电压范围。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No camera calibration in &apos;%1&apos;: calibrate the camera first (Calibrate &gt; Camera).</source>
        <translation>“%1”中没有相机标定：请先标定相机（标定 &gt; 相机）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(none chosen)</source>
        <translation>（未选择）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No session folder: choose one first (File &gt; New session).</source>
        <translation>没有会话文件夹：请先选择一个（文件 &gt; 新建会话）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Camera: %1 x %2 px, calibrated (RMS %3 px), from &apos;%4&apos;.</source>
        <translation>相机：%1 x %2 px，已标定（RMS %3 px），来自“%4”。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No camera, galvo and laser connected: only pose folders already in the session can be solved.</source>
        <translation>未连接相机、振镜和激光器：只能对会话中已有的位姿文件夹求解。</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Finding the stripe range needs the camera calibration and the camera, galvo and laser.</source>
        <translation>查找光条范围需要相机标定以及相机、振镜和激光器。</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Sweeping the galvo with the laser on...</source>
        <translation>正在开启激光扫动振镜...</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Sweep cancelled; the range is unchanged.</source>
        <translation>扫动已取消；范围未改变。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweep failed: %1</source>
        <translation>扫动失败：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Find stripe range: %1</source>
        <translation>查找光条范围：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No voltage put the stripe on the board. Check that the laser is visible on the board, or set the range by hand.</source>
        <translation>没有任何电压使光条落在标定板上。请检查标定板上能否看到激光，或手动设置范围。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The stripe crosses the board from %1 V to %2 V (%3 of %4 coarse voltages); the range is set to it. Boards at other distances see the stripe at slightly other voltages: voltages whose stripe crosses fewer than 2 boards are skipped by the solve.</source>
        <translation>光条在 %1 V 至 %2 V 之间穿过标定板（粗扫 %4 个电压中的 %3 个）；范围已设为该区间。位于其他距离的标定板会在略有不同的电压下看到光条：光条穿过的标定板少于 2 块的电压会在求解时被跳过。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Galvo stripe range: %1 V to %2 V</source>
        <translation>振镜光条范围：%1 V 至 %2 V</translation>
    </message>
</context>
<context>
    <name>stria::gui::GalvoSolvePage</name>
    <message>
        <location filename="../app/gui/wizards/galvo_solve_page.cpp" line="+23"/>
        <source>Galvo calibration: solve</source>
        <translation>振镜标定：求解</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Board pose from every laser-off image, stripe centres on the board from every laser image, one plane per voltage, then the galvo model. Runs from the files in the session, so it can be repeated at any time.</source>
        <translation>由每张关闭激光的图像求标定板位姿，由每张激光图像求标定板上的光条中心，每个电压拟合一个平面，然后求解振镜模型。基于会话中的文件运行，因此可随时重复。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Solve again</source>
        <translation>重新求解</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Pose</source>
        <translation>位姿</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Image</source>
        <translation>图像</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Voltage (V)</source>
        <translation>电压 (V)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stripe points on the board</source>
        <translation>标定板上的光条点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Used</source>
        <translation>已使用</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>No camera calibration: calibrate the camera first.</source>
        <translation>没有相机标定：请先标定相机。</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Solving from &apos;%1&apos;...</source>
        <translation>正在根据“%1”求解...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Galvo calibration: solving from %1</source>
        <translation>振镜标定：正在根据 %1 求解</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Solved in %1 s: %2 model, %3 voltages from %4 board poses, RMS %5 mm. Next shows the results.</source>
        <translation>求解用时 %1 s：%2模型，来自 %4 个标定板位姿的 %3 个电压，RMS %5 mm。点击“下一步”查看结果。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Solve cancelled.</source>
        <translation>求解已取消。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Solve failed: %1</source>
        <translation>求解失败：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Galvo calibration failed: %1</source>
        <translation>振镜标定失败：%1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no: %1</source>
        <translation>否：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::GalvoWizard</name>
    <message>
        <location filename="../app/gui/wizards/galvo_wizard.cpp" line="+14"/>
        <source>Galvo (laser plane) calibration</source>
        <translation>振镜（激光平面）标定</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeCaptureList</name>
    <message>
        <location filename="../app/gui/wizards/handeye_capture_list.cpp" line="+19"/>
        <source>Pose</source>
        <translation>位姿</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Board distance [mm]</source>
        <translation>标定板距离 [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PnP RMS [px]</source>
        <translation>PnP RMS [px]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Check</source>
        <translation>检查</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Delete pose</source>
        <translation>删除位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Moves the pose&apos;s image and pose file to the session&apos;s trash folder</source>
        <translation>将该位姿的图像和位姿文件移到会话的回收文件夹</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>inconsistent</source>
        <translation>不一致</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ok</source>
        <translation>正常</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeCapturePage</name>
    <message>
        <location filename="../app/gui/wizards/handeye_capture_page.cpp" line="+31"/>
        <source>Hand-eye and tool: poses</source>
        <translation>手眼与工具：位姿</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Turn the board in front of the camera about varied axes. Every capture (image and robot pose) is written to the session at once.</source>
        <translation>在相机前绕不同的轴转动标定板。每次采集（图像和机器人位姿）都会立即写入会话。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Captured poses</source>
        <translation>已采集的位姿</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Cannot analyse %1: %2</source>
        <translation>无法分析 %1：%2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Pose plan</source>
        <translation>位姿计划</translation>
    </message>
    <message>
        <location line="+11"/>
        <source> deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Poses:</source>
        <translation>位姿数：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Turns:</source>
        <translation>转角：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Present board (virtual rig)</source>
        <translation>展示标定板（虚拟装置）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Virtual rig only: moves the robot so the board faces the camera, the plan&apos;s starting pose (with a real cell, jog it there)</source>
        <translation>仅限虚拟装置：移动机器人使标定板正对相机，作为计划的起始位姿（在真实单元中请点动到该处）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Generate plan</source>
        <translation>生成计划</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plans poses around the robot&apos;s current pose</source>
        <translation>围绕机器人当前位姿规划位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run plan</source>
        <translation>执行计划</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Turn [deg]</source>
        <translation>转角 [°]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Axis (base)</source>
        <translation>轴（基坐标系）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Capture and checks</source>
        <translation>采集与检查</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Manual: jog the robot (robot panel), then</source>
        <translation>手动：点动机器人（机器人面板），然后</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stores the image and the robot pose now (the robot must stand still)</source>
        <translation>立即保存图像和机器人位姿（机器人必须静止）</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Cannot read the session&apos;s hand-eye captures: %1</source>
        <translation>无法读取会话中的手眼采集数据：%1</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n pose(s) already in the session are listed and used.</source>
        <translation>
            <numerusform>已列出并使用会话中已有的 %n 个位姿。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Reading the session&apos;s hand-eye captures...</source>
        <translation>正在读取会话中的手眼采集数据...</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Checks failed: %1</source>
        <translation>检查失败：%1</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>planned (probe)</source>
        <translation>已规划（试探）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>planned</source>
        <translation>已规划</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>moving...</source>
        <translation>移动中...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>captured %1</source>
        <translation>已采集 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>(centre)</source>
        <translation>（中心）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Robot motion</source>
        <translation>机器人运动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot will now %1 at reduced speed.

Make sure nobody is in the cell and nothing is in the way. Stop (Esc) ends the motion; the robot&apos;s own emergency stop is the safety device.

Move the robot?</source>
        <translation>机器人现在将降速%1。

请确保单元内无人且无障碍物。停止（Esc）可结束运动；机器人自身的急停才是安全装置。

移动机器人吗？</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Present board works on the virtual rig only: jog the robot so the camera sees the whole board, square on, then generate the plan.</source>
        <translation>“展示标定板”仅适用于虚拟装置：请点动机器人，使相机正对并完整看到标定板，然后生成计划。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The virtual robot cannot hold the board square to the camera from here.</source>
        <translation>虚拟机器人无法从此处使标定板正对相机。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>turn the board to face the camera</source>
        <translation>转动标定板使其正对相机</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The robot refused the move: %1</source>
        <translation>机器人拒绝了该移动：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Moving the board in front of the camera...</source>
        <translation>正在将标定板移到相机前...</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Planning needs a connected robot and the camera calibration.</source>
        <translation>规划需要已连接的机器人和相机标定。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The robot is moving: plan when it stands still.</source>
        <translation>机器人正在移动：请在其静止后再规划。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Cannot plan: %1</source>
        <translation>无法规划：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No planned pose keeps the board in view and is reachable from here: bring the board in front of the camera (Present board, or jog the robot) and plan again.</source>
        <translation>没有既可达又能使标定板保持在视野内的规划位姿：请将标定板移到相机前（使用“展示标定板”或点动机器人），然后重新规划。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plan ready: press Run plan.</source>
        <translation>计划就绪：请按“执行计划”。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Generate a plan first.</source>
        <translation>请先生成计划。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every planned pose is done; generate a new plan for more.</source>
        <translation>所有已规划位姿均已完成；如需更多，请生成新计划。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>move through the planned poses</source>
        <translation>依次移动到各规划位姿</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>%1: board %2.</source>
        <translation>%1：标定板 %2。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 (kept on disk; not used).</source>
        <translation>%1：%2（保留在磁盘上；不使用）。</translation>
    </message>
    <message>
        <location line="-434"/>
        <source>fewer than 3 captures show the board</source>
        <translation>能看到标定板的采集少于 3 次</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The board faces the camera. Generate the plan around this pose.</source>
        <translation>标定板已正对相机。请围绕此位姿生成计划。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Move failed: %1</source>
        <translation>移动失败：%1</translation>
    </message>
    <message>
        <location line="+339"/>
        <source>A capture is under way.</source>
        <translation>正在进行采集。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The session&apos;s captures are still being read.</source>
        <translation>仍在读取会话中的采集数据。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No robot connected: a hand-eye capture needs the robot&apos;s pose.</source>
        <translation>未连接机器人：手眼采集需要机器人位姿。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The robot is moving: capture when it stands still.</source>
        <translation>机器人正在移动：请在其静止后再采集。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Capture failed: %1</source>
        <translation>采集失败：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Capturing...</source>
        <translation>正在采集...</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Captured %1 (%2).</source>
        <translation>已采集 %1（%2）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Captured %1; looking for the board in it...</source>
        <translation>已采集 %1；正在其中查找标定板...</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 shows no board: moved to %2.</source>
        <translation>%1 中没有标定板：已移到 %2。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 shows no board; delete it: %2</source>
        <translation>%1 中没有标定板；请删除它：%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>board not in view</source>
        <translation>标定板不在视野内</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Wait until the robot and the capture are done before deleting.</source>
        <translation>请等待机器人运动和采集完成后再删除。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 moved to %2.</source>
        <translation>%1 已移到 %2。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot delete %1: %2</source>
        <translation>无法删除 %1：%2</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeChecksPanel</name>
    <message>
        <location filename="../app/gui/wizards/handeye_checks_panel.cpp" line="+39"/>
        <source>%1 mm away, tilted %2 deg, PnP %3 px</source>
        <translation>距离 %1 mm，倾斜 %2°，PnP %3 px</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+25"/>
        <source>no capture yet</source>
        <translation>尚无采集</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Largest rotation between two stations (at least 5 deg; 20 deg or more determines the rotation well)</source>
        <translation>两个位姿之间的最大转角（至少 5°；20° 或以上可较好地确定旋转）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>How far the rotation axes spread (at least 5 deg; 30 deg or more is good)</source>
        <translation>各旋转轴的分散程度（至少 5°；30° 或以上为佳）</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+39"/>
        <source>needs 3 poses</source>
        <translation>需要 3 个位姿</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>Board (live):</source>
        <translation>标定板（实时）：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last capture:</source>
        <translation>上次采集：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotation range:</source>
        <translation>旋转范围：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Axis spread:</source>
        <translation>轴分散度：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Consistency:</source>
        <translation>一致性：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>not found in the image</source>
        <translation>图像中未找到</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>found (no camera model)</source>
        <translation>已找到（无相机模型）</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+3"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <location line="+11"/>
        <source>%n usable pose(s); the checks need 3.</source>
        <translation>
            <numerusform>%n 个可用位姿；检查需要 3 个。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%n usable pose(s); the motion determines X and Y.</source>
        <translation>
            <numerusform>%n 个可用位姿；运动可确定 X 和 Y。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>all %1 pose pairs agree (tolerance %2 deg, %3 mm)</source>
        <translation>全部 %1 个位姿对一致（容差 %2°，%3 mm）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 of %2 pairs outside the tolerance (%3); no pose stands out</source>
        <translation>%2 个位姿对中有 %1 个超出容差（%3）；没有明显异常的单个位姿</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>inconsistent: %1. Delete and capture again (a wrong robot pose, a moved board or a misdetection).</source>
        <translation>不一致：%1。请删除后重新采集（可能是机器人位姿错误、标定板移动或误检测）。</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeLivePanel</name>
    <message>
        <location filename="../app/gui/wizards/handeye_live_panel.cpp" line="+22"/>
        <source>Live image</source>
        <translation>实时图像</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyePlanRunner</name>
    <message numerus="yes">
        <location filename="../app/gui/wizards/handeye_plan_runner.cpp" line="+26"/>
        <source>%n pose(s) planned around the robot&apos;s current pose</source>
        <translation>
            <numerusform>已围绕机器人当前位姿规划 %n 个位姿</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (refused while planning: %1 unreachable, %2 with the board out of view)</source>
        <translation>（规划时被拒绝：%1 个不可达，%2 个标定板超出视野）</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Where the board sits on the flange is not known yet, so the plan starts with small probing turns; the other %n pose(s) are planned from those captures when they are done.</source>
        <translation>
            <numerusform>标定板在法兰上的位置尚未知，因此计划从小幅试探转动开始；其余 %n 个位姿将在这些采集完成后据此规划。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Measuring the board in the probe captures...</source>
        <translation>正在试探采集中测量标定板...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Plan done: %1 of %2 poses captured.</source>
        <translation>计划完成：已采集 %1/%2 个位姿。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Moving to pose %1 of %2...</source>
        <translation>正在移动到位姿 %1/%2...</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot plan the remaining %1 poses: %2</source>
        <translation>无法规划其余 %1 个位姿：%2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot plan the remaining poses: %1</source>
        <translation>无法规划其余位姿：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 poses planned from the probes&apos; estimate of the board on the flange (refused: %2 unreachable, %3 with the board out of view).</source>
        <translation>已根据试探估计的标定板在法兰上的位置规划 %1 个位姿（被拒绝：%2 个不可达，%3 个标定板超出视野）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No further pose keeps the board in view and is reachable from here.</source>
        <translation>从此处没有其他既可达又能使标定板保持在视野内的位姿。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Stopped after three failed poses in a row: %1</source>
        <translation>连续三个位姿失败后已停止：%1</translation>
    </message>
    <message>
        <location line="+61"/>
        <location line="+2"/>
        <source>Stopped.</source>
        <translation>已停止。</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeResultsPage</name>
    <message>
        <location filename="../app/gui/wizards/handeye_results_page.cpp" line="+40"/>
        <source>pose</source>
        <translation>位姿</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>residual</source>
        <translation>残差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inconsistent</source>
        <translation>不一致</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Hand-eye and tool: results</source>
        <translation>手眼与工具：结果</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The chosen solution. Save it into the project&apos;s calibration file.</source>
        <translation>所选的解。请将其保存到项目的标定文件中。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Poses</source>
        <translation>位姿</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Translation residual per pose</source>
        <translation>各位姿的平移残差</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotation residual per pose</source>
        <translation>各位姿的旋转残差</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reprojection RMS per view</source>
        <translation>各视图的重投影 RMS</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Save to calibration file</source>
        <translation>保存到标定文件</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Saved.</source>
        <translation>已保存。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not saved yet: the calibration file &apos;%1&apos; is unchanged.</source>
        <translation>尚未保存：标定文件“%1”未改变。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>No solution.</source>
        <translation>无解。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 mm; %2 deg (1 sigma, about the parent frame&apos;s axes)</source>
        <translation>%1 mm；%2°（1 sigma，绕父坐标系的各轴）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>estimated for the refined solution only</source>
        <translation>仅对优化解进行估计</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>X = T_base_cam (camera in the robot base)</source>
        <translation>X = T_base_cam（相机在机器人基坐标系中）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>X = T_flange_cam (camera on the flange)</source>
        <translation>X = T_flange_cam（相机在法兰上）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>  std of X</source>
        <translation>  X 的标准差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Y = T_flange_board (board on the flange)</source>
        <translation>Y = T_flange_board（标定板在法兰上）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Y = T_base_board (board in the robot base)</source>
        <translation>Y = T_base_board（标定板在机器人基坐标系中）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>  std of Y</source>
        <translation>  Y 的标准差</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>T_flange_tool (tool frame, Eq. 11)</source>
        <translation>T_flange_tool（工具坐标系，式 11）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>  from the drawing T_tool_board</source>
        <translation>  由图纸 T_tool_board 得到</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>T_flange_tool</source>
        <translation>T_flange_tool</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not computed (no mount drawing)</source>
        <translation>未计算（无安装图纸）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not computed (eye-in-hand)</source>
        <translation>未计算（eye-in-hand）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Residual RMS</source>
        <translation>残差 RMS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 deg, %2 mm</source>
        <translation>%1°，%2 mm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; reprojection %1 px</source>
        <translation>；重投影 %1 px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Poses used</source>
        <translation>使用的位姿</translation>
    </message>
    <message>
        <location line="+25"/>
        <location line="+2"/>
        <source>translation</source>
        <translation>平移</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+2"/>
        <source>rotation</source>
        <translation>旋转</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+1"/>
        <source>reprojection</source>
        <translation>重投影</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No views skipped.</source>
        <translation>未跳过任何视图。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skipped views: %1</source>
        <translation>跳过的视图：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nothing to save: solve first.</source>
        <translation>没有可保存的内容：请先求解。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Saved the handeye and tool sections to &apos;%1&apos;.</source>
        <translation>已将手眼和工具部分保存到“%1”。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Saved the handeye section to &apos;%1&apos;.</source>
        <translation>已将手眼部分保存到“%1”。</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Saving to &apos;%1&apos; failed: %2</source>
        <translation>保存到“%1”失败：%2</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeSetupPage</name>
    <message>
        <location filename="../app/gui/wizards/handeye_setup_page.cpp" line="+55"/>
        <source>Hand-eye and tool: setup</source>
        <translation>手眼与工具：设置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the camera and the board are mounted, where the board sits on the tool, and the session folder the captures go to.</source>
        <translation>相机和标定板的安装方式、标定板在工具上的位置，以及存放采集数据的会话文件夹。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Mounting</source>
        <translation>安装方式</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Eye-to-hand: camera fixed in the cell, board on the robot&apos;s tool (as in the paper)</source>
        <translation>眼在手外（eye-to-hand）：相机固定在单元中，标定板装在机器人工具上（与论文相同）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Eye-in-hand: camera on the flange, board fixed in the cell</source>
        <translation>眼在手上（eye-in-hand）：相机装在法兰上，标定板固定在单元中</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Board on the tool (mount drawing, for the tool frame)</source>
        <translation>工具上的标定板（安装图纸，用于工具坐标系）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>None (no tool frame)</source>
        <translation>无（不标定工具坐标系）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paper form (Eq. 10)</source>
        <translation>论文形式（式 10）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Transform</source>
        <translation>变换</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Only the hand-eye relation is calibrated; the calibration file gets no tool section.</source>
        <translation>只标定手眼关系；标定文件中不包含工具部分。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Rotation:</source>
        <translation>旋转：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>R = [0 1 0; 0 0 1; 1 0 0] (board axes in the tool frame, the paper&apos;s mount)</source>
        <translation>R = [0 1 0; 0 0 1; 1 0 0]（标定板坐标轴在工具坐标系中的表示，即论文中的安装方式）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Offsets t0, t1, t2:</source>
        <translation>偏移 t0、t1、t2：</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+5"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Board origin in the tool frame:</source>
        <translation>标定板原点在工具坐标系中的位置：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rotation A, B, C (KUKA ABC):</source>
        <translation>旋转 A、B、C（KUKA ABC）：</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>tool_board.yaml (docs/handeye.md)</source>
        <translation>tool_board.yaml (docs/handeye.md)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+18"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="-4"/>
        <location line="+55"/>
        <source>Session folder</source>
        <translation>会话文件夹</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Board-on-tool drawing</source>
        <translation>标定板在工具上的安装图纸</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mount drawing (*.yaml *.yml *.json)</source>
        <translation>安装图纸 (*.yaml *.yml *.json)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No calibration file is set for the project. The hand-eye calibration measures the board with the calibrated camera: set the calibration file and calibrate the camera first (Calibrate &gt; Camera).</source>
        <translation>项目未设置标定文件。手眼标定要用已标定的相机测量标定板：请设置标定文件并先标定相机（标定 &gt; 相机）。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The calibration file &apos;%1&apos; cannot be read (see the log). Fix it or calibrate the camera again (Calibrate &gt; Camera).</source>
        <translation>无法读取标定文件“%1”（见日志）。请修复该文件或重新标定相机（标定 &gt; 相机）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The calibration file &apos;%1&apos; does not exist yet: calibrate the camera first (Calibrate &gt; Camera).</source>
        <translation>标定文件“%1”尚不存在：请先标定相机（标定 &gt; 相机）。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The calibration file &apos;%1&apos; has no camera section: calibrate the camera first (Calibrate &gt; Camera). The hand-eye calibration measures the board with it.</source>
        <translation>标定文件“%1”中没有相机部分：请先标定相机（标定 &gt; 相机）。手眼标定要用它测量标定板。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The tool frame comes from the board on the tool, which needs the eye-to-hand setup.</source>
        <translation>工具坐标系由工具上的标定板得出，这需要眼在手外（eye-to-hand）的安装方式。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Camera: %1 x %2 px, fx %3 px, RMS %4 px, from &apos;%5&apos;.</source>
        <translation>相机：%1 x %2 px，fx %3 px，RMS %4 px，来自“%5”。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Warning: the connected camera gives %1 x %2 images.</source>
        <translation>警告：已连接的相机输出 %1 x %2 的图像。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Choose a folder for the captures.</source>
        <translation>请为采集数据选择文件夹。</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>%n hand-eye pose(s) already in this session are listed and used; new captures are added to them.</source>
        <translation>
            <numerusform>已列出并使用本会话中已有的 %n 个手眼位姿；新的采集将追加到其中。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Existing session without hand-eye captures.</source>
        <translation>现有会话中没有手眼采集数据。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new session is created here.</source>
        <translation>将在此处创建新会话。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No robot connected: only the captures already in the session can be solved.</source>
        <translation>未连接机器人：只能对会话中已有的采集数据求解。</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>No tool frame: moved the session&apos;s mount drawing to &apos;%1&apos;.</source>
        <translation>不标定工具坐标系：已将会话中的安装图纸移到“%1”。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Choose the session folder and the mount drawing.</source>
        <translation>请选择会话文件夹和安装图纸。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&apos;%1&apos; is not a session folder (no session.yaml) and no camera is connected to start one.</source>
        <translation>“%1”不是会话文件夹（没有 session.yaml），且未连接相机，无法新建会话。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot use this setup: %1</source>
        <translation>无法使用此设置：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeSolvePage</name>
    <message>
        <location filename="../app/gui/wizards/handeye_solve_page.cpp" line="+40"/>
        <source>Hand-eye and tool: solve</source>
        <translation>手眼与工具：求解</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every method on the same captures. Choose the one to save; the refined solution (corner reprojection over all views) is usually the best.</source>
        <translation>所有方法使用相同的采集数据。请选择要保存的解；优化解（对所有视图做角点重投影优化）通常最好。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save</source>
        <translation>保存</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rotation residual RMS [deg]</source>
        <translation>旋转残差 RMS [°]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Translation residual RMS [mm]</source>
        <translation>平移残差 RMS [mm]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reprojection RMS [px]</source>
        <translation>重投影 RMS [px]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Solve again</source>
        <translation>重新求解</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>No camera calibration: calibrate the camera first.</source>
        <translation>没有相机标定：请先标定相机。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 shows no board: delete it on the previous page before solving.</source>
        <translation>%1 中没有标定板：请在求解前于上一页将其删除。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Solved with %1 poses in %2 s.</source>
        <translation>已用 %1 个位姿求解，耗时 %2 s。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Solve cancelled.</source>
        <translation>求解已取消。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Solve failed: %1</source>
        <translation>求解失败：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hand-eye solve failed: %1</source>
        <translation>手眼求解失败：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Solving (%1 saved)...</source>
        <translation>正在求解（已保存 %1 个）...</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Eye-to-hand: X = T_base_cam, Y = T_flange_board.</source>
        <translation>眼在手外（eye-to-hand）：X = T_base_cam，Y = T_flange_board。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eye-in-hand: X = T_flange_cam, Y = T_base_board.</source>
        <translation>眼在手上（eye-in-hand）：X = T_flange_cam，Y = T_base_board。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 poses used.</source>
        <translation>使用了 %1 个位姿。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Skipped: %1.</source>
        <translation>已跳过：%1。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Inconsistent poses: %1 (consider deleting them and solving again).</source>
        <translation>不一致的位姿：%1（建议删除后重新求解）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The tool frame is computed from the mount drawing.</source>
        <translation>工具坐标系由安装图纸计算得出。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No tool frame (no mount drawing).</source>
        <translation>不标定工具坐标系（无安装图纸）。</translation>
    </message>
</context>
<context>
    <name>stria::gui::HandEyeWizard</name>
    <message>
        <location filename="../app/gui/wizards/handeye_wizard.cpp" line="+13"/>
        <source>Hand-eye and tool calibration</source>
        <translation>手眼与工具标定</translation>
    </message>
</context>
<context>
    <name>stria::gui::JogControls</name>
    <message>
        <location filename="../app/gui/jog_controls.cpp" line="+57"/>
        <source>Joints</source>
        <translation>关节</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cartesian</source>
        <translation>笛卡尔</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tool speed of jogs and moves (reduced speed; the robot&apos;s limit is the maximum)</source>
        <translation>点动和移动时的工具速度（降速运行；上限为机器人的限速）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> deg/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Joint speed of joint jogs and moves to a target</source>
        <translation>关节点动以及移动到目标时的关节速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Speed:</source>
        <translation>速度：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint speed:</source>
        <translation>关节速度：</translation>
    </message>
    <message>
        <location line="+20"/>
        <location line="+76"/>
        <source> deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-74"/>
        <source>Step:</source>
        <translation>步长：</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>A%1</source>
        <translation>A%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jog %1 by minus one step</source>
        <translation>将 %1 点动负一步</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Jog %1 by plus one step</source>
        <translation>将 %1 点动正一步</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Base</source>
        <translation>基坐标系</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+49"/>
        <source>Tool</source>
        <translation>工具坐标系</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Frame:</source>
        <translation>坐标系：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RX</source>
        <translation>RX</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RY</source>
        <translation>RY</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RZ</source>
        <translation>RZ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 minus one step</source>
        <translation>%1 负一步</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 plus one step</source>
        <translation>%1 正一步</translation>
    </message>
    <message>
        <location line="+15"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Step X Y Z:</source>
        <translation>步长 X Y Z：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step RX RY RZ:</source>
        <translation>步长 RX RY RZ：</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Tool (= flange: no tool calibration)</source>
        <translation>工具坐标系（= 法兰：未标定工具）</translation>
    </message>
</context>
<context>
    <name>stria::gui::LogView</name>
    <message>
        <location filename="../app/gui/log_dock.cpp" line="+16"/>
        <source>debug</source>
        <translation>调试</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Show:</source>
        <translation>显示：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Debug and above</source>
        <translation>调试及以上</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Info and above</source>
        <translation>信息及以上</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Warnings and errors</source>
        <translation>警告和错误</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Errors only</source>
        <translation>仅错误</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
</context>
<context>
    <name>stria::gui::MainWindow</name>
    <message>
        <location filename="../app/gui/main_window.cpp" line="+61"/>
        <source>Live view stopped: %1</source>
        <translation>实时画面已停止：%1</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Saturation</source>
        <translation>饱和</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Paint saturated pixels red</source>
        <translation>将饱和像素标为红色</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+32"/>
        <source>Fit</source>
        <translation>适应窗口</translation>
    </message>
    <message>
        <location line="-30"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Live view</source>
        <translation>实时画面</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> Colour by </source>
        <translation> 着色依据 </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Intensity</source>
        <translation>强度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit error</source>
        <translation>拟合误差</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Front</source>
        <translation>前视</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> Click: </source>
        <translation> 点击： </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Inspect</source>
        <translation>检视</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Teach target</source>
        <translation>示教目标</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Robot</source>
        <translation>机器人</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Taught targets</source>
        <translation>示教目标</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Distance to the fitted plane (mm)</source>
        <translation>到拟合平面的距离 (mm)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>prism vertex %1</source>
        <translation>棱柱顶点 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>located prism vertex</source>
        <translation>定位得到的棱柱顶点</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open project...</source>
        <translation>打开项目(&amp;O)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save project &amp;as...</source>
        <translation>项目另存为(&amp;A)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session &amp;folder...</source>
        <translation>会话文件夹(&amp;F)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Calibration file...</source>
        <translation>标定文件(&amp;C)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Import camera calibration (rig YAML, OpenCV YAML, ROS camera_info)...</source>
        <translation>导入相机标定(&amp;I) (rig YAML, OpenCV YAML, ROS camera_info)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Export camera calibration (OpenCV YAML, ROS camera_info)...</source>
        <translation>导出相机标定(&amp;E) (OpenCV YAML, ROS camera_info)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Device settings...</source>
        <translation>设备设置(&amp;D)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open c&amp;loud (PLY, PCD)...</source>
        <translation>打开点云(&amp;L) (PLY, PCD)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>E&amp;xport cloud (PLY, PCD, XYZ)...</source>
        <translation>导出点云(&amp;X) (PLY, PCD, XYZ)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Calibrate</source>
        <translation>标定(&amp;C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Camera...</source>
        <translation>相机(&amp;C)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Galvo laser planes...</source>
        <translation>振镜激光平面(&amp;G)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Hand-eye and tool...</source>
        <translation>手眼与工具(&amp;H)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Scan</source>
        <translation>扫描(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Scan...</source>
        <translation>扫描(&amp;S)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Target</source>
        <translation>目标(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Locate prism</source>
        <translation>定位棱柱(&amp;L)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Inspect by clicking</source>
        <translation>点击检视(&amp;I)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Teach by clicking</source>
        <translation>点击示教(&amp;T)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Robot</source>
        <translation>机器人(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Present board to camera (virtual rig)</source>
        <translation>向相机展示标定板(&amp;P)（虚拟装置）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>P&amp;ark robot out of view (virtual rig)</source>
        <translation>将机器人停放到视野外(&amp;A)（虚拟装置）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Live view</source>
        <translation>实时画面(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;3D view</source>
        <translation>三维视图(&amp;3)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Reset layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System default</source>
        <translation>系统默认</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About Stria</source>
        <translation>关于 Stria(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About Stria</source>
        <translation>关于 Stria</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;Stria %1&lt;/h3&gt;&lt;p&gt;Line-structured-light robot guidance workbench: camera, galvo laser planes, hand-eye and tool calibration, scanning, target location and robot positioning.&lt;/p&gt;&lt;p&gt;Units: millimetres and degrees. Stria is not a safety controller; the robot&apos;s own safety system must be able to stop it.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Stria %1&lt;/h3&gt;&lt;p&gt;线结构光机器人引导工作台：相机标定、振镜激光平面标定、手眼与工具标定、扫描、目标定位和机器人定位。&lt;/p&gt;&lt;p&gt;单位：毫米和度。Stria 不是安全控制器；机器人自身的安全系统必须能够使其停止。&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>no session folder</source>
        <translation>无会话文件夹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stria %1 - %2 - %3</source>
        <translation>Stria %1 - %2 - %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>unsaved project</source>
        <translation>未保存的项目</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Device settings</source>
        <translation>设备设置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close the calibration wizard or the scan dialog first: they use the devices.</source>
        <translation>请先关闭标定向导或扫描对话框：它们正在使用设备。</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+24"/>
        <source>Open project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Stria projects (*.stria);;All files (*)</source>
        <translation>Stria 项目 (*.stria);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Opened project %1</source>
        <translation>已打开项目 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+19"/>
        <source>Save project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>Stria projects (*.stria)</source>
        <translation>Stria 项目 (*.stria)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Saved project %1</source>
        <translation>已保存项目 %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Session folder (captures are written here as they are taken)</source>
        <translation>会话文件夹（采集数据随采随写到这里）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Calibration file (read and written by the calibration steps)</source>
        <translation>标定文件（由各标定步骤读取和写入）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>YAML (*.yaml *.yml)</source>
        <translation>YAML (*.yaml *.yml)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Import camera calibration</source>
        <translation>导入相机标定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stria rig calibration (*.yaml *.yml);;OpenCV camera YAML (*.yaml *.yml *.xml);;ROS camera_info (*.yaml *.yml)</source>
        <translation>Stria 装置标定 (*.yaml *.yml);;OpenCV 相机 YAML (*.yaml *.yml *.xml);;ROS camera_info (*.yaml *.yml)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stria rig calibration (*.yaml *.yml)</source>
        <translation>Stria 装置标定 (*.yaml *.yml)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Imported %1</source>
        <translation>已导入 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Import calibration</source>
        <translation>导入标定</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+16"/>
        <source>Export calibration</source>
        <translation>导出标定</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>The project has no camera calibration yet.</source>
        <translation>项目尚无相机标定。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export camera calibration</source>
        <translation>导出相机标定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OpenCV camera YAML (*.yaml);;ROS camera_info (*.yaml)</source>
        <translation>OpenCV 相机 YAML (*.yaml);;ROS camera_info (*.yaml)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Exported the camera calibration to %1</source>
        <translation>已将相机标定导出到 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+7"/>
        <source>Open cloud</source>
        <translation>打开点云</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Point clouds (*.ply *.pcd)</source>
        <translation>点云 (*.ply *.pcd)</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+4"/>
        <location line="+6"/>
        <source>Export cloud</source>
        <translation>导出点云</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>No cloud to export: scan first.</source>
        <translation>没有可导出的点云：请先扫描。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PLY (*.ply);;PCD (*.pcd);;ASCII XYZ (*.xyz)</source>
        <translation>PLY (*.ply);;PCD (*.pcd);;ASCII XYZ (*.xyz)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported the cloud to %1</source>
        <translation>已将点云导出到 %1</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window_scene.cpp" line="+83"/>
        <source>Robot: disconnected</source>
        <translation>机器人：未连接</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Robot %1: %2</source>
        <translation>机器人 %1：%2</translation>
    </message>
    <message>
        <source>Calibration chain</source>
        <translation>标定链</translation>
    </message>
</context>
<context>
    <name>stria::gui::MotionRunner</name>
    <message>
        <location filename="../app/gui/motion_runner.cpp" line="+24"/>
        <source>No robot connected.</source>
        <translation>未连接机器人。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The robot is already moving (wait, or press STOP).</source>
        <translation>机器人正在运动（请等待，或按停止）。</translation>
    </message>
</context>
<context>
    <name>stria::gui::ProgressPanel</name>
    <message>
        <location filename="../app/gui/progress_panel.cpp" line="+20"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Working...</source>
        <translation>正在处理...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cancelling...</source>
        <translation>正在取消...</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Failed: %1</source>
        <translation>失败：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::RobotPanel</name>
    <message>
        <location filename="../app/gui/robot_panel.cpp" line="+61"/>
        <source>X %1  Y %2  Z %3 mm</source>
        <translation>X %1  Y %2  Z %3 mm</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+50"/>
        <location line="+377"/>
        <location line="+14"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="-379"/>
        <source>STOP</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the robot now (Esc, anywhere in the application)</source>
        <translation>立即停止机器人（在应用程序任何位置按 Esc）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>The kinematics every plan, reach check and jog of this robot uses: a real robot&apos;s own (its controller&apos;s calibrated table), or the robot model chosen in the device settings when the controller sends none. The TCP offset is the controller&apos;s active TCP in the flange frame; Stria&apos;s poses are always the flange&apos;s.</source>
        <translation>该机器人每次规划、可达性检查和点动所用的运动学：真实机器人自身的（其控制器标定后的参数表），或在控制器不发送时于设备设置中选择的机器人型号。TCP 偏移是控制器当前 TCP 在法兰坐标系中的位姿；Stria 的位姿始终是法兰的位姿。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mode:</source>
        <translation>模式：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joints (deg):</source>
        <translation>关节 (°)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Convention:</source>
        <translation>位姿约定：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flange:</source>
        <translation>法兰：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kinematics:</source>
        <translation>运动学：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Last error:</source>
        <translation>最近的错误：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Jog</source>
        <translation>点动</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Move to target</source>
        <translation>移动到目标</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Target frame (tool into the surface)</source>
        <translation>目标坐标系（工具朝向表面内）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep the current flange orientation</source>
        <translation>保持当前法兰姿态</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Preview</source>
        <translation>预览</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move...</source>
        <translation>移动...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shows the plan and asks before anything moves</source>
        <translation>显示计划，并在任何运动前询问</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Target:</source>
        <translation>目标：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Approach:</source>
        <translation>接近方式：</translation>
    </message>
    <message>
        <location line="+60"/>
        <location line="+6"/>
        <source>Robot: %1</source>
        <translation>机器人：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Cannot connect: no devices (choose a backend first)</source>
        <translation>无法连接：没有设备（请先选择后端）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connected to %1</source>
        <translation>已连接到 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refused: disconnected (no devices)</source>
        <translation>已拒绝：未连接（没有设备）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Refused: disconnected (press Connect)</source>
        <translation>已拒绝：未连接（请按“连接”）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Refused: the robot reports it is disconnected</source>
        <translation>已拒绝：机器人报告其未连接</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Refused: the robot is moving (wait, or press STOP)</source>
        <translation>已拒绝：机器人正在移动（请等待，或按“停止”）</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Refused by the robot: %1</source>
        <translation>被机器人拒绝：%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Arrived within %1 mm / %2 deg, settled in %3 s</source>
        <translation>已到达，误差 %1 mm / %2 度，稳定用时 %3 秒</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Refused: no joint A%1</source>
        <translation>已拒绝：没有关节 A%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Jog A%1 by %2 deg</source>
        <translation>点动 A%1 %2°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refused: no Cartesian axis %1</source>
        <translation>已拒绝：没有笛卡尔轴 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Jog %1 by %2 %3 (%4 frame)</source>
        <translation>点动 %1 %2 %3（%4坐标系）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>tool</source>
        <translation>工具</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>base</source>
        <translation>基</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Robot: STOP</source>
        <translation>机器人：停止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>STOP sent</source>
        <translation>已发送停止指令</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>no robot (no devices)</source>
        <translation>无机器人（没有设备）</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Preview: flange %1</source>
        <translation>预览：法兰 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot reach the target: %1</source>
        <translation>无法到达目标：%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Move the robot to the target at reduced speed?

Flange: %1
Joints (deg): %2
Speed: at most %3 mm/s, %4 deg/s

Keep clear of the robot. STOP or Esc stops it.</source>
        <translation>以降速将机器人移动到目标？

法兰：%1
关节 (°)：%2
速度：最高 %3 mm/s，%4°/s

请远离机器人。按“停止”或 Esc 可使其停止。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Move the robot</source>
        <translation>移动机器人</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move cancelled: nothing moved</source>
        <translation>移动已取消：未发生任何运动</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Refused: the robot moved while the confirmation was open; plan again</source>
        <translation>已拒绝：确认对话框打开期间机器人发生了移动；请重新规划</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Moving to the target: flange %1</source>
        <translation>正在移动到目标：法兰 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No target in the base frame: teach or locate one (with a hand-eye calibration)</source>
        <translation>基坐标系中没有目标：请示教或定位一个目标（需要手眼标定）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&lt;b&gt;Disconnected&lt;/b&gt; (no devices)</source>
        <translation>&lt;b&gt;未连接&lt;/b&gt;（没有设备）</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+16"/>
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Connected&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;已连接&lt;/b&gt;：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;b&gt;Disconnected&lt;/b&gt;</source>
        <translation>&lt;b&gt;未连接&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1%2
TCP offset (%3, %4, %5) mm, turned %6 deg</source>
        <translation>%1%2
TCP 偏移 (%3, %4, %5) mm，转角 %6 度</translation>
    </message>
    <message>
        <source>The calibration is stale:
%1Move with it anyway?

</source>
        <translation>标定已过期：
%1仍要使用它移动吗？

</translation>
    </message>
</context>
<context>
    <name>stria::gui::ScanDialog</name>
    <message>
        <location filename="../app/gui/scan_dialog.cpp" line="+37"/>
        <source>Scan</source>
        <translation>扫描</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exposure of the laser frames relative to the camera&apos;s exposure.</source>
        <translation>激光帧的曝光相对于相机曝光的比例。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Auto exposure for the surface (starts at the factor)</source>
        <translation>按表面自动曝光（从该系数开始）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Takes test frames at a few voltages first and scales the exposure until the stripe&apos;s bright end is at 80% of full scale: dark surfaces get a clear stripe, bright ones do not clip. The factor used is stored in scan.yaml.</source>
        <translation>先在几个电压下拍摄测试帧，并调整曝光，直到光条亮端达到满量程的 80%：暗表面得到清晰的光条，亮表面不会饱和。所用系数保存在 scan.yaml 中。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Take a laser-off background frame first</source>
        <translation>先拍摄一张关闭激光的背景帧</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>cam (camera frame)</source>
        <translation>cam（相机坐标系）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>base (robot base, needs hand-eye)</source>
        <translation>base（机器人基坐标系，需要手眼标定）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>next free scan_NNN</source>
        <translation>下一个空闲的 scan_NNN</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>To</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steps</source>
        <translation>步数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Exposure factor</source>
        <translation>曝光系数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cloud frame</source>
        <translation>点云坐标系</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweep name</source>
        <translation>扫描名称</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Start scan</source>
        <translation>开始扫描</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>No devices are connected.</source>
        <translation>未连接任何设备。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a session folder first (File &gt; Session folder).</source>
        <translation>请先选择会话文件夹（文件 &gt; 会话文件夹）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The calibration file needs the camera and galvo sections; calibrate them first.</source>
        <translation>标定文件需要相机和振镜部分；请先完成这两项标定。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Scan: %1</source>
        <translation>扫描：%1</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Scanning...</source>
        <translation>正在扫描...</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>%1 frames, %2 valid points of %3; processing %4 frames/s.
Frames: %5
Cloud: %6</source>
        <translation>%1 帧，%3 个点中有效点 %2 个；处理速度 %4 帧/秒。
帧：%5
点云：%6</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Scan saved: %1 (%2 valid points)</source>
        <translation>扫描已保存：%1（%2 个有效点）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Scan cancelled; the frames taken so far stay in the session.</source>
        <translation>扫描已取消；已拍摄的帧保留在会话中。</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <source>Scan failed: %1</source>
        <translation>扫描失败：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Scan cancelled</source>
        <translation>扫描已取消</translation>
    </message>
</context>
<context>
    <name>stria::gui::TargetPanel</name>
    <message>
        <location filename="../app/gui/target_panel.cpp" line="+23"/>
        <source>Locate prism</source>
        <translation>定位棱柱</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Prism width x height x length in mm (the drawing&apos;s dimensions).</source>
        <translation>棱柱的宽 x 高 x 长，单位 mm（图纸尺寸）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Prism W x H x L (mm)</source>
        <translation>棱柱 宽 x 高 x 长 (mm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Locate prism in the current cloud</source>
        <translation>在当前点云中定位棱柱</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No target located yet.</source>
        <translation>尚未定位目标。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Inspect (click points in the 3D view)</source>
        <translation>检视（在三维视图中点击点）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plane fit radius</source>
        <translation>平面拟合半径</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>cloud frame (mm)</source>
        <translation>点云坐标系 (mm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>base (mm)</source>
        <translation>基坐标系 (mm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>index</source>
        <translation>索引</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Clear picks</source>
        <translation>清除选点</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>No cloud: scan first or open a cloud file (File &gt; Open cloud).</source>
        <translation>没有点云：请先扫描或打开点云文件（文件 &gt; 打开点云）。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Prism size: %1</source>
        <translation>棱柱尺寸：%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+1"/>
        <source>Locate failed: %1</source>
        <translation>定位失败：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Vertex (%1): %2, %3, %4 mm; ridge %5 mm</source>
        <translation>顶点 (%1)：%2, %3, %4 mm；棱线 %5 mm</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>
In base: %1, %2, %3 mm</source>
        <translation>
基坐标系中：%1, %2, %3 mm</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>no hand-eye</source>
        <translation>无手眼标定</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Distance #%1-#%2: %3 mm</source>
        <translation>距离 #%1-#%2：%3 mm</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Plane fit within %1 mm: normal %2, %3, %4; RMS %5 mm over %6 points</source>
        <translation>%1 mm 范围内的平面拟合：法向量 %2, %3, %4；RMS %5 mm，共 %6 个点</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plane fit: %1</source>
        <translation>平面拟合：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::TargetsFile</name>
    <message>
        <location filename="../app/gui/targets_file.cpp" line="+26"/>
        <source>targets file &apos;%1&apos;: %2</source>
        <translation>目标文件“%1”：%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>missing key &apos;%1&apos;</source>
        <translation>缺少键“%1”</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&apos;%1&apos; must be %2</source>
        <translation>“%1”必须是%2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>target &apos;%1&apos;: frame &apos;%2&apos; is neither base nor cam</source>
        <translation>目标“%1”：坐标系“%2”既不是 base 也不是 cam</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>cannot open for writing (%1)</source>
        <translation>无法打开以写入（%1）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cannot write (%1)</source>
        <translation>无法写入（%1）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>does not exist</source>
        <translation>不存在</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>cannot open for reading (%1)</source>
        <translation>无法打开以读取（%1）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>not valid JSON at byte %1: %2</source>
        <translation>第 %1 字节处不是有效的 JSON：%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>expected a JSON object at the top level</source>
        <translation>顶层应为 JSON 对象</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>a number</source>
        <translation>数字</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&apos;format_version&apos; must be a positive integer</source>
        <translation>“format_version”必须是正整数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>format_version %1 was written by a newer Stria (this one reads up to %2)</source>
        <translation>format_version %1 由更新版本的 Stria 写入（此版本最高只能读取 %2）</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+20"/>
        <source>a list</source>
        <translation>列表</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>&apos;%1&apos; must be an object</source>
        <translation>“%1”必须是对象</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a string</source>
        <translation>字符串</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&apos;%1.frame&apos; is &apos;%2&apos;; expected base or cam</source>
        <translation>“%1.frame”为“%2”；应为 base 或 cam</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&apos;%1.T_target&apos; has %2 numbers; expected 16 (row-major 4x4)</source>
        <translation>“%1.T_target”有 %2 个数；应为 16 个（按行优先的 4x4 矩阵）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&apos;%1.T_target[%2]&apos; is not a finite number</source>
        <translation>“%1.T_target[%2]”不是有限数</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&apos;%1.T_target&apos; is not a rigid transform (%2)</source>
        <translation>“%1.T_target”不是刚体变换（%2）</translation>
    </message>
</context>
<context>
    <name>stria::gui::TeachPanel</name>
    <message>
        <location filename="../app/gui/teach_panel.cpp" line="+36"/>
        <source>point %1 is outside the cloud (%2 x %3 points)</source>
        <translation>点 %1 超出点云范围（%2 x %3 个点）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>point %1 of the cloud is not valid (no measurement there)</source>
        <translation>点云中的点 %1 无效（该处没有测量值）</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>pick (%1 points, rms %2 mm)</source>
        <translation>选点（%1 个点，rms %2 mm）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>cloudIndexForPixel: the cloud is in frame &apos;%1&apos;; expected cam</source>
        <translation>cloudIndexForPixel：点云位于坐标系“%1”中；应为 cam</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Click a point on the cloud in the 3D view (pick mode &quot;Teach target&quot;) or on the live image: the target is the point with its local surface normal.</source>
        <translation>在三维视图中点击点云上的一个点（点击模式“示教目标”）或在实时图像上点击：目标为该点及其局部表面法向量。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neighbourhood of the local plane fit that gives the surface normal</source>
        <translation>用于拟合局部平面以求表面法向量的邻域</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Surface fit radius:</source>
        <translation>表面拟合半径：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frame</source>
        <translation>坐标系</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Position (mm)</source>
        <translation>位置 (mm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A target needs a name</source>
        <translation>目标需要名称</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Move there...</source>
        <translation>移动到该处...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan, preview and (after your Yes) move the tool to the selected target</source>
        <translation>规划、预览并（在您确认“是”后）将工具移动到所选目标</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load...</source>
        <translation>加载...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save taught targets</source>
        <translation>保存示教的目标</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source>Targets (*.json)</source>
        <translation>目标 (*.json)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Load taught targets</source>
        <translation>加载示教的目标</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+6"/>
        <source>Teach: %1</source>
        <translation>示教：%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Double-click to rename</source>
        <translation>双击以重命名</translation>
    </message>
    <message>
        <location line="+40"/>
        <source> on %1</source>
        <translation>，来自 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Taught %1 (%2)</source>
        <translation>已示教 %1（%2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Taught %1 in the camera frame (no hand-eye calibration: the robot cannot go there yet)</source>
        <translation>已在相机坐标系中示教 %1（无手眼标定：机器人暂时无法移动到该处）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot teach there: %1</source>
        <translation>无法在该处示教：%1</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+11"/>
        <source>No cloud: scan or open one first</source>
        <translation>没有点云：请先扫描或打开点云</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No camera calibration: an image pixel cannot be related to the cloud</source>
        <translation>没有相机标定：无法将图像像素与点云对应</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The cloud is in the &apos;%1&apos; frame and there is no hand-eye calibration</source>
        <translation>点云位于“%1”坐标系中，且没有手眼标定</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No cloud point within %1 px of pixel (%2, %3)</source>
        <translation>像素 (%2, %3) 周围 %1 px 内没有点云点</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>pixel (%1, %2)</source>
        <translation>像素 (%1, %2)</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+20"/>
        <source>Select a target first</source>
        <translation>请先选择一个目标</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>%1 is in the camera frame: a hand-eye calibration is needed to move there</source>
        <translation>%1 位于相机坐标系中：需要手眼标定才能移动到该处</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No robot panel</source>
        <translation>没有机器人面板</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Moving to %1</source>
        <translation>正在移动到 %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Deleted %1</source>
        <translation>已删除 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Saved %1 targets to %2</source>
        <translation>已将 %1 个目标保存到 %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Loaded %1 targets from %2</source>
        <translation>已从 %2 加载 %1 个目标</translation>
    </message>
</context>
<context>
    <name>stria::gui::Tour</name>
    <message>
        <location filename="../app/gui/tour.cpp" line="+37"/>
        <source>Tour confirmed: %1</source>
        <translation>导览已确认：%1</translation>
    </message>
</context>
<context>
    <name>stria::gui::Workbench</name>
    <message>
        <location filename="../app/gui/workbench.cpp" line="+61"/>
        <source>Devices: virtual rig &apos;%1&apos; (%2)</source>
        <translation>设备：虚拟装置“%1”（%2）</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>virtual rig &apos;%1&apos;</source>
        <translation>虚拟装置“%1”</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>no devices</source>
        <translation>无设备</translation>
    </message>
    <message>
        <location line="-55"/>
        <source>The previous devices did not open again: %1</source>
        <translation>之前的设备无法重新打开：%1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Devices: %1</source>
        <translation>设备：%1</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Session folder: %1</source>
        <translation>会话文件夹：%1</translation>
    </message>
</context>
<context>
    <name>stria::handeye::Method</name>
    <message>
        <location filename="../core/handeye/methods.cpp" line="+11"/>
        <source>Linear (paper)</source>
        <translation>线性（论文）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SHAH</source>
        <translation>SHAH</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>LI</source>
        <translation>LI</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Refined</source>
        <translation>优化</translation>
    </message>
</context>
<context>
    <name>stria::widgets::LiveView</name>
    <message>
        <location filename="../widgets/live_view.cpp" line="+280"/>
        <source>R %1 G %2 B %3</source>
        <translation>R %1 G %2 B %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No image</source>
        <translation>无图像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8-bit BGR</source>
        <translation>8 位 BGR</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1-bit</source>
        <translation>%1 位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 x %2, %3, zoom %4x</source>
        <translation>%1 x %2，%3，缩放 %4x</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, %1 fps</source>
        <translation>，%1 fps</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, %2: %3</source>
        <translation>%1, %2：%3</translation>
    </message>
</context>
<context>
    <name>stria::widgets::PlotWidget</name>
    <message>
        <location filename="../widgets/plot_widget.cpp" line="+70"/>
        <source>Outlier</source>
        <translation>离群值</translation>
    </message>
    <message>
        <location line="+171"/>
        <source>[%1]</source>
        <translation>[%1]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <location line="+264"/>
        <source>No data</source>
        <translation>无数据</translation>
    </message>
    <message>
        <location line="+332"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 ± %2</source>
        <translation>%1 ± %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+8"/>
        <location line="+1"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
</context>
<context>
    <name>stria::widgets::SceneView</name>
    <message>
        <location filename="../widgets/scene_view.cpp" line="+559"/>
        <source>Intensity (DN)</source>
        <translation>强度 (DN)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Height z in %1 (mm)</source>
        <translation>%1 中的高度 z (mm)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Fit error (mm)</source>
        <translation>拟合误差 (mm)</translation>
    </message>
    <message>
        <location line="+514"/>
        <source>Display frame: %1</source>
        <translation>显示坐标系：%1</translation>
    </message>
</context>
</TS>
