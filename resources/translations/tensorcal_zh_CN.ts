<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>Ids</name>
    <message>
        <source>components</source>
        <translation>张量分量</translation>
    </message>
    <message>
        <source>ct</source>
        <translation>C_T</translation>
    </message>
    <message>
        <source>i1</source>
        <translation>I1</translation>
    </message>
    <message>
        <source>lm</source>
        <translation>Levenberg-Marquardt</translation>
    </message>
    <message>
        <source>da-lm</source>
        <translation>DA-LM</translation>
    </message>
    <message>
        <source>columns</source>
        <translation>姿态列 qw,qx,qy,qz</translation>
    </message>
    <message>
        <source>plan</source>
        <translation>引导计划的名义姿态</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>零偏</translation>
    </message>
    <message>
        <source>offset+scale</source>
        <translation>零偏和标度</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>线性</translation>
    </message>
    <message>
        <source>dragonfly</source>
        <translation>蜻蜓算法</translation>
    </message>
    <message>
        <source>levenberg-marquardt</source>
        <translation>Levenberg-Marquardt</translation>
    </message>
    <message>
        <source>covariance</source>
        <translation>协方差</translation>
    </message>
    <message>
        <source>robust-refit</source>
        <translation>稳健重拟合</translation>
    </message>
</context>
<context>
    <name>Messages</name>
    <message>
        <source>{n} complete {n|sample|samples} for {p} parameters: at least {min} needed</source>
        <translation>完整样本 {n} 个{n||}，待估参数 {p} 个：至少需要 {min} 个样本</translation>
    </message>
    <message>
        <source>{n} {n|sample|samples} for {p} parameters: at least {min} needed</source>
        <translation>样本 {n} 个{n||}，待估参数 {p} 个：至少需要 {min} 个样本</translation>
    </message>
    <message>
        <source>objective i1: I1 of the measured, non-symmetric tensor is 0 on a large set where the tensor is not 0; LM often stalls in these spurious minima (ct converges)</source>
        <translation>目标函数 I1：实测张量不对称，其 I1 在张量不为 0 的大片区域上为 0；LM 常停滞于这些伪极小值（C_T 可收敛）</translation>
    </message>
    <message>
        <source>dragonfly result at the bound of {parameter} (box [{lower}, {upper}] in scaled units): consider wider DA bounds</source>
        <translation>蜻蜓算法结果位于 {parameter} 的搜索边界上（缩放单位下的范围 [{lower}, {upper}]）：请考虑放宽 DA 搜索范围</translation>
    </message>
    <message>
        <source>standard deviations from the components residual (the invariant residual is not differentiable where the tensor is 0)</source>
        <translation>标准差由张量分量残差求得（不变量残差在张量为 0 处不可微）</translation>
    </message>
    <message>
        <source>no total field given (--field) and no f_ref column: F = median |B| = {F} nT, so the absolute scale of the sensor is not determined</source>
        <translation>未给出总场（--field），也无 f_ref 列：取 F = |B| 的中位数 = {F} nT，因此传感器的绝对标度未确定</translation>
    </message>
    <message>
        <source>ellipsoid fit failed (readings do not span an ellipsoid): LM starts from a sphere</source>
        <translation>椭球拟合失败（读数不构成椭球）：LM 以球面为初值</translation>
    </message>
    <message>
        <source>pipeline &apos;{pipeline}&apos; does not apply to the scalar model: LM from the ellipsoid fit</source>
        <translation>流程“{pipeline}”不适用于标量模型：以椭球拟合为初值用 LM 求解</translation>
    </message>
    <message>
        <source>LM stopped at the iteration limit ({max})</source>
        <translation>LM 达到迭代次数上限（{max}）而停止</translation>
    </message>
    <message>
        <source>Jacobian not finite during LM</source>
        <translation>LM 迭代中雅可比矩阵出现非有限值</translation>
    </message>
    <message>
        <source>residual not finite at the start</source>
        <translation>LM 起点处残差不是有限值</translation>
    </message>
    <message>
        <source>LM failed: {reason}</source>
        <translation>LM 失败：{reason}</translation>
    </message>
    <message>
        <source>calibration cancelled</source>
        <translation>校正已取消</translation>
    </message>
    <message>
        <source>dragonfly cancelled</source>
        <translation>蜻蜓算法搜索已取消</translation>
    </message>
    <message>
        <source>all {p} parameters determined (rank {rank} of {p}, condition number {condition})</source>
        <translation>全部 {p} 个参数均已确定（秩 {rank}/{p}，条件数 {condition}）</translation>
    </message>
    <message>
        <source> (rank {rank} of {p})</source>
        <translation>（秩 {rank}/{p}）</translation>
    </message>
    <message>
        <source>the {axis} column of P{sensor} cannot be separated from Q{sensor} (the field&apos;s {axis} component hardly varies: rotations about {axis} only?)</source>
        <translation>P{sensor} 的 {axis} 列无法与 Q{sensor} 分离（磁场 {axis} 分量几乎不变：是否只绕 {axis} 轴转动？）</translation>
    </message>
    <message>
        <source>{names} not determined</source>
        <translation>{names} 未确定</translation>
    </message>
    <message>
        <source>sensor {sensor}: {names} not determined</source>
        <translation>传感器 {sensor}：{names} 未确定</translation>
    </message>
    <message>
        <source>sensor {sensor}: offset, scale and non-orthogonality determined (condition number {condition})</source>
        <translation>传感器 {sensor}：零偏、标度因数和非正交角均已确定（条件数 {condition}）</translation>
    </message>
    <message>
        <source>its rotation is not observable from |B| (P reported upper triangular, in the sensor&apos;s own x axis and x-y plane)</source>
        <translation>其旋转无法由 |B| 观测（P 按上三角形式给出，以该传感器自身的 x 轴和 x-y 平面为基准）</translation>
    </message>
    <message>
        <source>sensors 2-4 aligned to sensor 1 (the array frame is sensor 1&apos;s frame)</source>
        <translation>传感器 2–4 已对准传感器 1（阵列坐标系即传感器 1 的坐标系）</translation>
    </message>
    <message>
        <source>not identifiable: {verdict}</source>
        <translation>不可辨识：{verdict}</translation>
    </message>
    <message>
        <source>uniform field: closed-form linear least squares on the tensor components (the global optimum of sum C_T^2), then an LM polish on the {objective} residual</source>
        <translation>均匀场：先对张量分量做闭式线性最小二乘（即 sum C_T^2 的全局最优），再以“{objective}”残差做 LM 精修</translation>
    </message>
    <message>
        <source>non-uniform field: the tensor is not 0, only its invariants are constant, so DA global search then LM on the {objective} residual with the constant c estimated (C_T is the invariant that converges; I1 of the measured tensor has spurious minima)</source>
        <translation>非均匀场：张量不为 0，只有其不变量为常数，因此先做 DA 全局搜索，再以“{objective}”残差做 LM，并估计常数 c（C_T 这一不变量能收敛；实测张量的 I1 有伪极小值）</translation>
    </message>
    <message>
        <source>requested: closed-form linear least squares</source>
        <translation>按指定：闭式线性最小二乘</translation>
    </message>
    <message>
        <source>requested: {pipeline}</source>
        <translation>按指定：{pipeline}</translation>
    </message>
    <message>
        <source>scalar model: LM on |P B + Q| - F from an algebraic ellipsoid fit</source>
        <translation>标量模型：以代数椭球拟合为初值，用 LM 求解 |P B + Q| - F</translation>
    </message>
    <message>
        <source>full model: sensor 1 by LM on |P B + Q| - F (ellipsoid-fit start), then sensors 2-4 aligned to corrected sensor 1 by closed-form linear least squares (uniform field)</source>
        <translation>完整模型：传感器 1 以椭球拟合为初值，用 LM 求解 |P B + Q| - F；再用闭式线性最小二乘将传感器 2–4 对准校正后的传感器 1（均匀场）</translation>
    </message>
    <message>
        <source>simulation truth: the corrections that undo the simulated sensor errors</source>
        <translation>仿真真值：抵消仿真传感器误差的校正量</translation>
    </message>
    <message>
        <source>The calibration was computed from another log (SHA-256 {sha256}...): the statistics are those of this log.</source>
        <translation>此校正由另一份日志计算得出（SHA-256 {sha256}...）：统计量取自本日志。</translation>
    </message>
    <message>
        <source>gradient signal over one baseline ({signal} nT) is under 20 times the noise ({noise} nT): the target is too far for the baseline</source>
        <translation>一个基线上的梯度信号（{signal} nT）不到噪声（{noise} nT）的 20 倍：对此基线而言目标过远</translation>
    </message>
    <message>
        <source>no calibration and no background log: uncorrected sensor errors enter the gradient directly</source>
        <translation>既无校正也无背景日志：未校正的传感器误差直接进入梯度</translation>
    </message>
    <message>
        <source>tensor ill-conditioned (condition {condition}): the moment is nearly perpendicular to the line of sight (dead zone)</source>
        <translation>张量病态（条件数 {condition}）：磁矩几乎垂直于视线方向（盲区）</translation>
    </message>
    <message>
        <source>target within {baselines} baselines: closed-form finite-difference error ~{error} m</source>
        <translation>目标距离在 {baselines} 个基线以内：闭式解的有限差分误差约 {error} m</translation>
    </message>
    <message>
        <source>STAR (4 C_T / |grad C_T|) needs the tensor at several points and this log has one array position: range bracketed from NSS and |B| (within a factor of 2), no position</source>
        <translation>STAR（4 C_T / |grad C_T|）需要多个位置上的张量，而本日志只有一个阵列位置：仅由 NSS 和 |B| 给出距离范围（误差在 2 倍以内），不给出位置</translation>
    </message>
    <message>
        <source>closed-form truncation error expected ~{error} m (2.3 (L/r)^2 r)</source>
        <translation>闭式解的截断误差预计约 {error} m（2.3 (L/r)^2 r）</translation>
    </message>
    <message>
        <source>one sample: noise estimated from the fit residual</source>
        <translation>只有一个样本：噪声由拟合残差估计</translation>
    </message>
    <message>
        <source>the data do not determine the position (singular fit Jacobian)</source>
        <translation>数据不能确定位置（拟合的雅可比矩阵奇异）</translation>
    </message>
    <message>
        <source>position poorly determined: sd {sd} m at {distance} m</source>
        <translation>位置确定精度差：距离 {distance} m 处标准差 {sd} m</translation>
    </message>
    <message>
        <source>z sign ambiguous: the mirror position (z = {z} m) fits within 3 sigma of the noise (the array is planar; a background log resolves it)</source>
        <translation>z 的符号不确定：镜像位置（z = {z} m）的拟合差异在噪声的 3 倍标准差以内（阵列为平面；提供背景日志可消除）</translation>
    </message>
    <message>
        <source>fit residual {residual} nT is {ratio} times the noise: the data do not fit one dipole (sensor errors, a second source, or motion)</source>
        <translation>拟合残差 {residual} nT，为噪声的 {ratio} 倍：数据不符合单个偶极子（传感器误差、另有磁源或运动）</translation>
    </message>
    <message>
        <source>a two-pass log cannot be split by segment for positioning: log target and background as separate files</source>
        <translation>两次测量的日志不能按 segment 拆分用于定位：请将目标和背景分别记录为单独的文件</translation>
    </message>
    <message>
        <source>the log has a segment column with &quot;background&quot; but no segment named &quot;target&quot;</source>
        <translation>日志的 segment 列中有 &quot;background&quot;，但没有名为 &quot;target&quot; 的段</translation>
    </message>
    <message>
        <source>the background log&apos;s layout differs from the target log&apos;s</source>
        <translation>背景日志的阵列布局与目标日志不同</translation>
    </message>
    <message>
        <source>the background log has no sample with every sensor measured</source>
        <translation>背景日志中没有所有传感器均有测量的样本</translation>
    </message>
    <message>
        <source>no target sample with every sensor measured (segment &quot;target&quot;)</source>
        <translation>没有所有传感器均有测量的目标样本（segment 为 &quot;target&quot;）</translation>
    </message>
    <message>
        <source>positioning needs a four-sensor tensor array (layout=cross)</source>
        <translation>定位需要四传感器张量阵列（layout=cross）</translation>
    </message>
    <message>
        <source>no target samples</source>
        <translation>没有目标样本</translation>
    </message>
    <message>
        <source>the correction has fewer than 4 sensors</source>
        <translation>校正中的传感器少于 4 个</translation>
    </message>
    <message>
        <source>target readings are not finite</source>
        <translation>目标读数不是有限值</translation>
    </message>
    <message>
        <source>range from invariants needs the anomaly: give a background log (or a &quot;background&quot; segment)</source>
        <translation>由不变量求距离需要异常场：请提供背景日志（或 segment 为 &quot;background&quot; 的行）</translation>
    </message>
    <message>
        <source>the closed form needs the anomaly B: give a background log (or a &quot;background&quot; segment), or use the fit</source>
        <translation>闭式解需要异常场 B：请提供背景日志（或 segment 为 &quot;background&quot; 的行），或改用偶极子拟合</translation>
    </message>
    <message>
        <source>the tensor is singular: no closed-form position</source>
        <translation>张量奇异：无法给出闭式解位置</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>the dipole fit found no solution</source>
        <translation>偶极子拟合未找到解</translation>
    </message>
    <message>
        <source>The plan has no steps.</source>
        <translation>计划中没有步骤。</translation>
    </message>
    <message>
        <source>Step {number} of {of}: {action}</source>
        <translation>第 {number} 步（共 {of} 步）：{action}</translation>
    </message>
    <message>
        <source>Pass A (sensors at 1 &amp; 3), step {number} of {of}: {action}</source>
        <translation>A 次（传感器装在 1、3 号位），第 {number} 步（共 {of} 步）：{action}</translation>
    </message>
    <message>
        <source>Pass B (sensors at 2 &amp; 4), step {number} of {of}: {action}</source>
        <translation>B 次（传感器装在 2、4 号位），第 {number} 步（共 {of} 步）：{action}</translation>
    </message>
    <message>
        <source>turn the table to {heading}°, hold {hold} s.</source>
        <translation>转台转至 {heading}°，保持 {hold} 秒。</translation>
    </message>
    <message>
        <source>tilt the vertical axis to {tilt}° about {axis}, turn the table to {heading}°, hold {hold} s.</source>
        <translation>将竖轴绕 {axis} 轴倾斜至 {tilt}°，转台转至 {heading}°，保持 {hold} 秒。</translation>
    </message>
    <message>
        <source>Next: {step}</source>
        <translation>下一步：{step}</translation>
    </message>
    <message>
        <source>Pass A done. Move the sensors to positions 2 &amp; 4, then repeat the steps. {next}</source>
        <translation>A 次完成。请将传感器移至 2、4 号位，再重复各步。{next}</translation>
    </message>
    <message>
        <source>Hold still: {held} of {hold} s. {next}</source>
        <translation>保持静止：{held} / {hold} 秒。{next}</translation>
    </message>
    <message>
        <source>{n|The one step|All {n} steps} recorded: open the Calibrate tab.</source>
        <translation>{n||}{n} 步已全部记录，请打开“校正”页。</translation>
    </message>
    <message>
        <source>Enough data: {n} orientations, coverage {coverage} %, quick calibration identifiable (max C_T {ct_before} -&gt; {ct_after} nT/m).</source>
        <translation>数据已足够：{n} 个姿态，覆盖率 {coverage} %，快速校正可辨识（C_T 最大值 {ct_before} → {ct_after} nT/m）。</translation>
    </message>
    <message>
        <source>Not enough data yet: {missing}.</source>
        <translation>数据尚不足：{missing}。</translation>
    </message>
    <message>
        <source>the quick calibration is not identifiable yet (turn about another axis)</source>
        <translation>快速校正尚不可辨识（请绕另一轴转动）</translation>
    </message>
    <message>
        <source>{n} of {min} orientations recorded</source>
        <translation>已记录 {n} 个姿态，共需 {min} 个</translation>
    </message>
    <message>
        <source>coverage {coverage} % of the {min} % needed</source>
        <translation>覆盖率 {coverage} %，需要 {min} %</translation>
    </message>
    <message>
        <source>{file}, line {line}: {reason}</source>
        <translation>{file}，第 {line} 行：{reason}</translation>
    </message>
    <message>
        <source>unknown keyword &apos;{word}&apos; (a line is hold_s, move_s, two_pass, tolerance_deg or step)</source>
        <translation>未知关键字“{word}”（每行应为 hold_s、move_s、two_pass、tolerance_deg 或 step）</translation>
    </message>
    <message>
        <source>{key} needs one number of seconds (hold_s above 0, move_s 0 or more), got &apos;{text}&apos;</source>
        <translation>{key} 需要一个秒数（hold_s 大于 0，move_s 不小于 0），实际为“{text}”</translation>
    </message>
    <message>
        <source>two_pass needs yes or no, got &apos;{text}&apos;</source>
        <translation>two_pass 需要 yes 或 no，实际为“{text}”</translation>
    </message>
    <message>
        <source>a step is &apos;step x|y TILT HEADING&apos; (tilt axis, then degrees: tilt within 180, heading within 360), got &apos;{text}&apos;</source>
        <translation>步骤格式为“step x|y 倾角 航向”（倾斜轴，然后为度数：倾角不超过 180，航向不超过 360），实际为“{text}”</translation>
    </message>
    <message>
        <source>more than {max} steps</source>
        <translation>步骤超过 {max} 个</translation>
    </message>
    <message>
        <source>{file} lists no step (a line &apos;step x 0 0&apos; is one)</source>
        <translation>{file} 未列出任何步骤（例如一行“step x 0 0”即为一步）</translation>
    </message>
    <message>
        <source>{file} cannot be read: {reason}</source>
        <translation>无法读取 {file}：{reason}</translation>
    </message>
    <message>
        <source>{file} is larger than {max_kB} kB: not a plan</source>
        <translation>{file} 大于 {max_kB} kB：不是计划文件</translation>
    </message>
    <message>
        <source>; </source>
        <translation>；</translation>
    </message>
    <message>
        <source>{n} {n|parameter is|parameters are} determined but imprecise (noise-limited, not a missing rotation): {list}</source>
        <translation>{n} 个参数{n||}已确定但不精确（受噪声限制，并非缺少旋转）：{list}</translation>
    </message>
    <message>
        <source>the {stage} stage stopped without meeting its tolerances: {reason}</source>
        <translation>{stage} 阶段停止时未达到其容差：{reason}</translation>
    </message>
    <message>
        <source>the correction makes the data worse: {quantity} RMS {after} {unit} after, {before} {unit} before</source>
        <translation>校正使数据变差：{quantity} 均方根校正后 {after} {unit}，校正前 {before} {unit}</translation>
    </message>
    <message>
        <source>{n} {n|sample|samples} with a residual beyond the outlier threshold (chi-square 0.9999 of the MAD noise {sigma} {unit}) down-weighted by the {loss} loss; {where}: {list}</source>
        <translation>{n} 个样本{n||}的残差超过离群阈值（MAD 噪声 {sigma} {unit} 的卡方 0.9999 分位），已由 {loss} 损失降权；{where}：{list}</translation>
    </message>
    <message>
        <source>robust loss not applied to the {objective} objective: the fit is least squares, so outliers weigh fully</source>
        <translation>稳健损失未用于 {objective} 目标：该拟合为最小二乘，离群点全权重参与</translation>
    </message>
    <message>
        <source>overfitting: the held-out residual ({held_out} {unit} RMS) is {ratio} times the in-sample one ({in_sample} {unit}); more attitudes would fix it</source>
        <translation>过拟合：留出残差（均方根 {held_out} {unit}）是样本内残差（{in_sample} {unit}）的 {ratio} 倍；增加姿态可解决</translation>
    </message>
    <message>
        <source>held-out {quantity} RMS {held_out} {unit}: at the noise floor ({floor} {unit} from the estimated sensor noise)</source>
        <translation>留出 {quantity} 均方根 {held_out} {unit}：已达噪声底（由估计的传感器噪声得 {floor} {unit}）</translation>
    </message>
    <message>
        <source>held-out {quantity} RMS {held_out} {unit}: {ratio} times the noise floor ({floor} {unit} from the estimated sensor noise): model error remains</source>
        <translation>留出 {quantity} 均方根 {held_out} {unit}：为噪声底（由估计的传感器噪声得 {floor} {unit}）的 {ratio} 倍：仍有模型误差</translation>
    </message>
    <message>
        <source>held-out {quantity} RMS {held_out} {unit}: the noise floor is unknown (consecutive samples do not resolve the sensor noise: the attitude changes too much between samples); hold each attitude for a few samples, or turn slower, to measure it</source>
        <translation>留出 {quantity} 均方根 {held_out} {unit}：噪声底未知（相邻样本分辨不出传感器噪声：样本间姿态变化过大）；每个姿态保持几个样本或转得更慢即可测得</translation>
    </message>
    <message>
        <source>no total field given (--field) and no f_ref column: F = {field} nT, the geometric-mean radius of the fitted ellipsoid (det P = 1: the sensor keeps its own mean gain), so the absolute scale of the sensor is not determined</source>
        <translation>未给出总场（--field）且无 f_ref 列：F = {field} nT，取拟合椭球的几何平均半径（det P = 1：传感器保持其自身平均增益），因此传感器的绝对标度未确定</translation>
    </message>
    <message>
        <source>the site gradient needs the array's attitude: the log has no qw,qx,qy,qz columns (log them from the turntable encoder or an IMU, or use --attitude plan for a guided turntable log with a step column)</source>
        <translation>场地梯度需要阵列的姿态：日志中没有 qw,qx,qy,qz 列（请从转台编码器或 IMU 记录姿态，或对带 step 列的引导转台日志使用 --attitude plan）</translation>
    </message>
    <message>
        <source>temperature coefficients not identifiable: the samples span {span_C} degC, less than {min_C} degC (log a warm-up, or a second rotation at another temperature)</source>
        <translation>温度系数不可辨识：样本温度跨度为 {span_C} °C，小于 {min_C} °C（请记录预热过程，或在另一温度下再做一次旋转）</translation>
    </message>
    <message>
        <source>logging the array's attitude (qw,qx,qy,qz, or a guided log's step with --attitude plan) makes the site gradient identifiable: calibrate with --site-gradient</source>
        <translation>记录阵列姿态（qw,qx,qy,qz，或引导日志的 step 配合 --attitude plan）可使场地梯度可辨识：请使用 --site-gradient 校准</translation>
    </message>
    <message>
        <source>site terms: closed-form linear least squares on the tensor components jointly with the site gradient G_lab (attitudes: {attitude}), then a Gauss-Newton polish</source>
        <translation>场地项：在张量分量上与场地梯度 G_lab 联合做闭式线性最小二乘（姿态：{attitude}），再做一步 Gauss-Newton 精化</translation>
    </message>
    <message>
        <source>site terms: closed-form linear least squares on the tensor components jointly with the temperature terms ({model}), then a Gauss-Newton polish</source>
        <translation>场地项：在张量分量上与温度项（{model}）联合做闭式线性最小二乘，再做一步 Gauss-Newton 精化</translation>
    </message>
    <message>
        <source>site terms: closed-form linear least squares on the tensor components jointly with the site gradient G_lab (attitudes: {attitude}) and the temperature terms ({model}), then a Gauss-Newton polish</source>
        <translation>场地项：在张量分量上与场地梯度 G_lab（姿态：{attitude}）及温度项（{model}）联合做闭式线性最小二乘，再做一步 Gauss-Newton 精化</translation>
    </message>
    <message>
        <source>the site gradient and temperature terms need the paper model on the cross layout (the full and scalar models: not yet)</source>
        <translation>场地梯度和温度项需要十字布局上的论文模型（完整模型和标量模型：尚不支持）</translation>
    </message>
    <message>
        <source>the site gradient and temperature terms are fitted on the tensor components; objective {objective} would not see them (leave the objective automatic)</source>
        <translation>场地梯度和温度项在张量分量上拟合；目标函数 {objective} 无法反映它们（请将目标函数设为自动）</translation>
    </message>
    <message>
        <source>the calibration has a site gradient but this log has no attitudes: C_T after includes the site&apos;s own gradient</source>
        <translation>该校准含有场地梯度，但此日志没有姿态：校正后的 C_T 包含场地自身的梯度</translation>
    </message>
    <message>
        <source>{file} is marked not identifiable: the data did not determine this calibration; the export says so</source>
        <translation>{file} 被标记为不可辨识：数据未能确定此校准；导出文件中已注明</translation>
    </message>
    <message>
        <source>{file}: this calibration made C_T worse (RMS {before} -&gt; {after} nT/m)</source>
        <translation>{file}：此校准使 C_T 变差（均方根 {before} -&gt; {after} nT/m）</translation>
    </message>
    <message>
        <source>{file}: the calibration's outcome is {outcome}, not calibrated: do not use it; the export says so</source>
        <translation>{file}：此校准的结果为 {outcome}，不是已校准：请勿使用；导出文件中已注明</translation>
    </message>
    <message>
        <source>the array moves in the {data} data: sensor 1's field direction turns by up to {angle} deg between samples {first} and {last}, where the noise explains {limit} deg; locating needs the array and the target still: use a static stretch (mark the target and background while the array is still)</source>
        <translation>阵列在 {data} 数据中移动：传感器 1 的磁场方向在样本 {first} 到 {last} 之间最多转动 {angle} 度，而噪声只能解释 {limit} 度；定位需要阵列和目标保持静止：请使用静止的片段（在阵列静止时标记目标和背景）</translation>
    </message>
    <message>
        <source>no row of {file} has every sensor measured: the tensor and C_T columns are all dummies (*)</source>
        <translation>{file} 中没有任何一行测到全部传感器：张量和 C_T 列全部为空值（*）</translation>
    </message>
    <message>
        <source>register {path}: {reason}</source>
        <translation>仪器登记库 {path}：{reason}</translation>
    </message>
    <message>
        <source>{path} is not a TensorCal register: {reason}</source>
        <translation>{path} 不是 TensorCal 仪器登记库：{reason}</translation>
    </message>
    <message>
        <source>the register {path} has schema version {found}, newer than this program&apos;s {known}: use a newer TensorCal</source>
        <translation>仪器登记库 {path} 的结构版本为 {found}，比本程序的 {known} 新：请使用更新的 TensorCal</translation>
    </message>
    <message>
        <source>{file} names no instrument (no session.instrument): give --instrument</source>
        <translation>{file} 未注明仪器（没有 session.instrument）：请给出 --instrument</translation>
    </message>
    <message>
        <source>{file} is already in the register as calibration {id} of {instrument}</source>
        <translation>{file} 已作为 {instrument} 的第 {id} 次标定登记</translation>
    </message>
    <message>
        <source>no calibration {id} in the register</source>
        <translation>登记库中没有标定 {id}</translation>
    </message>
    <message>
        <source>{instrument} has {n} {n|calibration|calibrations} in the register: a diff needs two</source>
        <translation>{instrument} 在登记库中有 {n} 次标定{n||}：比较需要两次</translation>
    </message>
    <message>
        <source>no earlier calibration of {instrument} in the register</source>
        <translation>登记库中没有 {instrument} 更早的标定</translation>
    </message>
    <message>
        <source>no parameter {name} in the calibrations of {instrument}</source>
        <translation>{instrument} 的标定中没有参数 {name}</translation>
    </message>
    <message>
        <source>{file}: {reason}</source>
        <translation>限值文件 {file}：{reason}</translation>
    </message>
    <message>
        <source>calibrated on {kept} of {n} {n|sample|samples}</source>
        <translation>在 {n} 个样本{n||}中用 {kept} 个标定</translation>
    </message>
    <message>
        <source>time window {t0} s to {t1} s ({n} {n|sample|samples} outside it)</source>
        <translation>时间窗 {t0} s 至 {t1} s（窗外 {n} 个样本{n||}）</translation>
    </message>
    <message>
        <source>excluded by the operator: {t0} s to {t1} s ({n} {n|sample|samples})</source>
        <translation>操作员排除：{t0} s 至 {t1} s（{n} 个样本{n||}）</translation>
    </message>
    <message>
        <source>excluded as moving: {t0} s to {t1} s ({n} {n|sample|samples})</source>
        <translation>因运动排除：{t0} s 至 {t1} s（{n} 个样本{n||}）</translation>
    </message>
    <message>
        <source>excluded as outliers of an earlier fit: {n} {n|sample|samples}</source>
        <translation>作为先前拟合的离群点排除：{n} 个样本{n||}</translation>
    </message>
    <message>
        <source>moving segments detected with a stillness threshold of {still} nT (from the noise)</source>
        <translation>以静止阈值 {still} nT（由噪声求得）检测运动段</translation>
    </message>
    <message>
        <source>no static segment found (stillness threshold {still} nT): no sample was excluded as moving</source>
        <translation>未找到静止段（静止阈值 {still} nT）：没有样本因运动被排除</translation>
    </message>
    <message>
        <source>{n} {n|unreadable row was|unreadable rows were} skipped (lines {lines})</source>
        <translation>跳过了 {n} 个无法读取的行{n||}（第 {lines} 行）</translation>
    </message>
    <message>
        <source>the time window and exclusions leave no sample of {n} {n|sample|samples}</source>
        <translation>时间窗和排除范围去掉了全部 {n} 个样本{n||}</translation>
    </message>
    <message>
        <source>Recovered {n} {n|sample|samples} from {file}.</source>
        <translation>已从 {file} 恢复 {n} 个样本{n||}。</translation>
    </message>
    <message>
        <source>The final row (line {line}) was cut off by the interruption and was dropped.</source>
        <translation>最后一行（第 {line} 行）因中断而不完整，已丢弃。</translation>
    </message>
    <message>
        <source>{n} unreadable {n|row was|rows were} skipped (first: {first}).</source>
        <translation>已跳过 {n} 行无法读取的数据{n||}（第一处：{first}）。</translation>
    </message>
    <message>
        <source>Rotation {rotation}, at another temperature: {next}</source>
        <translation>第 {rotation} 次旋转（在另一温度下）：{next}</translation>
    </message>
    <message>
        <source>Temperature span so far {span_C} degC ({low_C} to {high_C} degC): enough for the temperature term (at least {min_C} degC).</source>
        <translation>目前温度跨度 {span_C} °C（{low_C} 至 {high_C} °C）：足以估计温度项（至少 {min_C} °C）。</translation>
    </message>
    <message>
        <source>Temperature span so far {span_C} degC ({low_C} to {high_C} degC): the temperature term needs at least {min_C} degC, else its coefficients are not identifiable. Repeat the rotation at another temperature.</source>
        <translation>目前温度跨度 {span_C} °C（{low_C} 至 {high_C} °C）：温度项至少需要 {min_C} °C，否则其系数不可辨识。请在另一温度下重复旋转。</translation>
    </message>
    <message>
        <source>Enough data: {n} orientations, coverage {coverage} %. One sensor: no gradient tensor, so no quick C_T check.</source>
        <translation>数据已足够：{n} 个朝向，覆盖率 {coverage} %。单个传感器：没有梯度张量，因此不做快速 C_T 检查。</translation>
    </message>
    <message>
        <source>stopped: the cost no longer decreased (relative change below {tolerance})</source>
        <translation>已停止：代价不再下降（相对变化低于 {tolerance}）</translation>
    </message>
    <message>
        <source>stopped: steps became negligibly small (relative step below {tolerance})</source>
        <translation>已停止：步长已小到可忽略（相对步长低于 {tolerance}）</translation>
    </message>
    <message>
        <source>stopped: the slope of the cost became negligibly small (below {tolerance})</source>
        <translation>已停止：代价的斜率已小到可忽略（低于 {tolerance}）</translation>
    </message>
    <message>
        <source>stopped: no step could decrease the cost further</source>
        <translation>已停止：没有任何步长能进一步降低代价</translation>
    </message>
    <message>
        <source>stopped: the robust weights settled (largest change below {tolerance})</source>
        <translation>已停止：稳健权重已稳定（最大变化低于 {tolerance}）</translation>
    </message>
    <message>
        <source>stopped at the iteration limit ({max}) before converging</source>
        <translation>在迭代上限（{max}）处停止，尚未收敛</translation>
    </message>
    <message>
        <source>stopped: the solver failed (its own reason is in the stage details)</source>
        <translation>已停止：求解器失败（其原因见阶段详情）</translation>
    </message>
    <message>
        <source>stopped: converged</source>
        <translation>已停止：已收敛</translation>
    </message>
    <message>
        <source>the date {date} is outside IGRF-14 ({first} to {last}): the model is not extrapolated</source>
        <translation>日期 {date} 超出 IGRF-14 的范围（{first} 至 {last}）：模型不外推</translation>
    </message>
    <message>
        <source>latitude {lat} is outside -90 to 90 degrees</source>
        <translation>纬度 {lat} 超出 -90 至 90 度</translation>
    </message>
    <message>
        <source>height {alt} is outside -100 km to 1000 km above the WGS84 ellipsoid</source>
        <translation>高度 {alt} 超出 WGS84 椭球面以上 -100 km 至 1000 km 的范围</translation>
    </message>
    <message>
        <source>attitude balance (cells) is not available with the site gradient and temperature terms: their fit is not weighted (use balance none)</source>
        <translation>姿态均衡（cells）不能与场地梯度和温度项同用：其拟合未加权（请用 balance none）</translation>
    </message>
    <message>
        <source>tolerance_deg needs one angle in degrees above 0 and at most 45, got &apos;{text}&apos;</source>
        <translation>tolerance_deg 需要一个大于 0、不超过 45 的角度（度），实际为“{text}”</translation>
    </message>
    <message>
        <source>{n|The one step|All {n} steps} recorded, but the data are not enough yet: see the box below.</source>
        <translation>{n||}{n} 步已全部记录，但数据仍不足：见下方提示框。</translation>
    </message>
    <message>
        <source>This attitude matches no step of the plan within {tolerance}: it counts as an extra orientation. {next}</source>
        <translation>该姿态在 {tolerance} 以内不符合计划中的任何一步，记为额外姿态。{next}</translation>
    </message>
    <message>
        <source>above the noise floor: {advice}</source>
        <translation>高于噪声下限：{advice}</translation>
    </message>
    <message>
        <source>the log has attitudes: estimate the site gradient</source>
        <translation>日志含有姿态：请估计场地梯度</translation>
    </message>
    <message>
        <source>the log has temperatures: add the temperature term</source>
        <translation>日志含有温度：请加入温度项</translation>
    </message>
    <message>
        <source>the site terms the log allows are in the fit: look for iron that moved near the array, or hold each attitude longer</source>
        <translation>日志允许的场地项已在拟合中：请检查阵列附近是否有移动过的铁磁物体，或让每个姿态保持更久</translation>
    </message>
    <message>
        <source>the log has neither attitudes nor temperatures: log them to estimate the site gradient or the temperature term</source>
        <translation>日志既无姿态也无温度：记录它们才能估计场地梯度或温度项</translation>
    </message>
</context>
<context>
    <name>ParamRows</name>
    <message>
        <source>Sensor %1</source>
        <translation>传感器 %1</translation>
    </message>
    <message>
        <source>n/d</source>
        <translation>未确定</translation>
    </message>
    <message>
        <source>P row %1</source>
        <translation>P 第 %1 行</translation>
    </message>
    <message>
        <source>Q (nT)</source>
        <translation>Q (nT)</translation>
    </message>
    <message>
        <source>scale factor (x, y, z)</source>
        <translation>标度因数 (x, y, z)</translation>
    </message>
    <message>
        <source>non-orthogonality (xy, xz, yz), deg</source>
        <translation>非正交角 (xy, xz, yz)，度</translation>
    </message>
    <message>
        <source>misalignment (x, y, z), deg</source>
        <translation>失准角 (x, y, z)，度</translation>
    </message>
    <message>
        <source>offset B0 (x, y, z), nT</source>
        <translation>零偏 B0 (x, y, z)，nT</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>场地</translation>
    </message>
    <message>
        <source>0 (fixed: upper-triangular P)</source>
        <translation>0（固定：P 为上三角）</translation>
    </message>
    <message>
        <source>not observable from |B|</source>
        <translation>无法由 |B| 观测</translation>
    </message>
</context>
<context>
    <name>PositioningRows</name>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>True position (m)</source>
        <translation>真实位置 (m)</translation>
    </message>
    <message>
        <source>True moment (A m^2)</source>
        <translation>真实磁矩 (A m^2)</translation>
    </message>
    <message>
        <source>Before correction</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>After correction</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>Uncorrected</source>
        <translation>未校正</translation>
    </message>
    <message>
        <source>status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>position (m)</source>
        <translation>位置 (m)</translation>
    </message>
    <message>
        <source>position sd (m)</source>
        <translation>位置标准差 (m)</translation>
    </message>
    <message>
        <source>distance (m)</source>
        <translation>距离 (m)</translation>
    </message>
    <message>
        <source>distance error (m)</source>
        <translation>距离误差 (m)</translation>
    </message>
    <message>
        <source>moment (A m^2)</source>
        <translation>磁矩 (A m^2)</translation>
    </message>
    <message>
        <source>|moment| (A m^2)</source>
        <translation>|磁矩| (A m^2)</translation>
    </message>
    <message>
        <source>fit residual rms (nT)</source>
        <translation>拟合残差均方根 (nT)</translation>
    </message>
    <message>
        <source>warnings</source>
        <translation>警告数</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>euler</source>
        <translation>闭式解（欧拉）</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>偶极子拟合</translation>
    </message>
    <message>
        <source>star</source>
        <translation>STAR</translation>
    </message>
    <message>
        <source>, uniform background fitted</source>
        <translation>，拟合均匀背景</translation>
    </message>
    <message>
        <source>, background log subtracted</source>
        <translation>，扣除背景日志</translation>
    </message>
</context>
<context>
    <name>QMenu</name>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>The language changes when TensorCal is restarted.</source>
        <translation>重新启动 TensorCal 后语言才会改变。</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>&lt;h2&gt;Nothing to calibrate yet&lt;/h2&gt;&lt;p&gt;Connect a device, open a log, or start the demo (File menu or the Acquire tab).&lt;/p&gt;&lt;p&gt;Then rotate the array through many attitudes and press &lt;b&gt;Calibrate&lt;/b&gt; (Ctrl+K).&lt;/p&gt;</source>
        <translation>&lt;h2&gt;尚无可校正的数据&lt;/h2&gt;&lt;p&gt;连接设备、打开日志或启动演示（“文件”菜单或“采集”页）。&lt;/p&gt;&lt;p&gt;然后将阵列转过多个姿态，再按&lt;b&gt;校正&lt;/b&gt;（Ctrl+K）。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Cannot create the journal folder %1.</source>
        <translation>无法创建日志目录 %1。</translation>
    </message>
    <message>
        <source>%1: no such device (unplugged, or the path is wrong).</source>
        <translation>%1：没有此设备（已拔出或路径错误）。</translation>
    </message>
    <message>
        <source>%1: permission denied, or the port is open in another program (on Linux, add yourself to the &apos;dialout&apos; group).</source>
        <translation>%1：权限不足，或端口已被其他程序打开（在 Linux 上请将自己加入 &apos;dialout&apos; 组）。</translation>
    </message>
    <message>
        <source>%1: already open.</source>
        <translation>%1：已打开。</translation>
    </message>
    <message>
        <source>%1: the device disappeared (unplugged or hung up).</source>
        <translation>%1：设备已断开（拔出或挂起）。</translation>
    </message>
    <message>
        <source>%1: the device refused the settings (%2).</source>
        <translation>%1：设备拒绝了这些设置（%2）。</translation>
    </message>
    <message>
        <source>%1: timed out.</source>
        <translation>%1：超时。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>| Ctrl+1, Ctrl+2, Ctrl+3 | Acquire, Calibrate, Positioning tab |</source>
        <translation>| Ctrl+1, Ctrl+2, Ctrl+3 | 采集、校正、定位选项卡 |</translation>
    </message>
    <message>
        <source>| Keys | Does |</source>
        <translation>| 按键 | 作用 |</translation>
    </message>
    <message>
        <source>The manual is not part of this build.</source>
        <translation>此版本未包含手册。</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>TensorCal manual</source>
        <translation>TensorCal 手册</translation>
    </message>
    <message>
        <source>%1: the device stopped answering (unplugged or hung up).</source>
        <translation>%1：设备停止响应（已拔出或已挂断）。</translation>
    </message>
    <message>
        <source>gradient (attitudes: %1)</source>
        <translation>梯度（姿态：%1）</translation>
    </message>
    <message>
        <source>temperature: %1</source>
        <translation>温度：%1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>not recorded in the log</source>
        <translation>日志中未记录</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>均方根</translation>
    </message>
    <message>
        <source>median</source>
        <translation>中位数</translation>
    </message>
    <message>
        <source>95th percentile</source>
        <translation>95 百分位</translation>
    </message>
    <message>
        <source>before correction</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>after correction</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>TensorCal calibration report</source>
        <translation>TensorCal 校正报告</translation>
    </message>
    <message>
        <source>TensorCal %1 calibration report, %2, log SHA-256 %3</source>
        <translation>TensorCal %1 校正报告，%2，日志 SHA-256 %3</translation>
    </message>
    <message>
        <source>Calibration report</source>
        <translation>校正报告</translation>
    </message>
    <message>
        <source>Cross-shaped magnetic gradient tensor array, %1 sensors, baseline %2 m</source>
        <translation>十字形磁梯度张量阵列，%1 个传感器，基线 %2 m</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>日期 (UTC)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>地点</translation>
    </message>
    <message>
        <source>Instrument</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>Array serials</source>
        <translation>阵列序列号</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>Log SHA-256</source>
        <translation>日志 SHA-256</translation>
    </message>
    <message>
        <source>Calibration file</source>
        <translation>校正文件</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>流程</translation>
    </message>
    <message>
        <source>Tensor norm C_T before and after correction</source>
        <translation>校正前后的张量范数 C_T</translation>
    </message>
    <message>
        <source>Distribution of C_T</source>
        <translation>C_T 分布</translation>
    </message>
    <message>
        <source>Invariant I1</source>
        <translation>不变量 I1</translation>
    </message>
    <message>
        <source>Estimated parameters (value ± standard deviation)</source>
        <translation>估计参数（值 ± 标准差）</translation>
    </message>
    <message>
        <source>%1: the values below are what the solver reached, not a usable calibration.</source>
        <translation>%1：以下数值只是求解器到达的结果，不是可用的校正。</translation>
    </message>
    <message>
        <source>Correction B = P B_m + Q per sensor; sensors not listed are references (identity).</source>
        <translation>每个传感器的校正 B = P B_m + Q；未列出的传感器为参考（单位矩阵）。</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>项</translation>
    </message>
    <message>
        <source>column 1 / x</source>
        <translation>第 1 列 / x</translation>
    </message>
    <message>
        <source>column 2 / y</source>
        <translation>第 2 列 / y</translation>
    </message>
    <message>
        <source>column 3 / z</source>
        <translation>第 3 列 / z</translation>
    </message>
    <message>
        <source>Physical errors</source>
        <translation>物理误差</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>Identifiability</source>
        <translation>可辨识性</translation>
    </message>
    <message>
        <source>The data determine every estimated parameter.</source>
        <translation>数据确定了每个估计参数。</translation>
    </message>
    <message>
        <source>The data do NOT determine every estimated parameter.</source>
        <translation>数据不能确定所有估计参数。</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>None.</source>
        <translation>无。</translation>
    </message>
    <message>
        <source>Solver summary</source>
        <translation>求解器摘要</translation>
    </message>
    <message>
        <source>Positioning check</source>
        <translation>定位检验</translation>
    </message>
    <message>
        <source>The log holds %1 samples, %2 of them complete (every sensor measured); %3 were used after the exclusions. The %4 model was fitted with the %5 objective by the %6 pipeline%7. In a uniform field every rotation invariant of the gradient tensor is zero at every attitude, so the invariants after correction measure what is left of the differential sensor errors.</source>
        <translation>日志包含 %1 个样本，其中 %2 个完整（所有传感器均有测量）；排除后使用了 %3 个。以 %5 目标、通过 %6 流程%7拟合了 %4 模型。在均匀场中，梯度张量的每个旋转不变量在任何姿态下都为零，因此校正后的不变量衡量的是剩余的传感器差分误差。</translation>
    </message>
    <message>
        <source>(date not recorded)</source>
        <translation>（未记录日期）</translation>
    </message>
    <message>
        <source>(version not recorded)</source>
        <translation>（未记录版本）</translation>
    </message>
    <message>
        <source>Calibrated by</source>
        <translation>标定软件</translation>
    </message>
    <message>
        <source>Calibrated from log</source>
        <translation>标定所用日志</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>TensorCal %1 on %2</source>
        <translation>TensorCal %1，%2</translation>
    </message>
    <message>
        <source>Total field error | |B| - F |</source>
        <translation>总场误差 | |B| - F |</translation>
    </message>
    <message>
        <source>| |B| - F | (nT)</source>
        <translation>| |B| - F | (nT)</translation>
    </message>
    <message>
        <source>Report written by</source>
        <translation>报告生成软件</translation>
    </message>
    <message>
        <source>Their standard deviations are propagated to first order from those of P and Q, taking the entries as independent (correlations are not kept), so they are indicative.</source>
        <translation>其标准差由 P 和 Q 的标准差按一阶传播得到，并假定各元素相互独立（未保留相关性），因此仅供参考。</translation>
    </message>
    <message>
        <source>From P = (T L A)^-1, Q = -P B0: scale factors from L, non-orthogonality from A, misalignment from the rotation T (degrees), offsets B0 = -(T L A) Q (nT).</source>
        <translation>由 P = (T L A)^-1、Q = -P B0 得到：标度因数来自 L，非正交角来自 A，失准角来自旋转 T（度），零偏 B0 = -(T L A) Q（nT）。</translation>
    </message>
    <message>
        <source>Data preparation</source>
        <translation>数据准备</translation>
    </message>
    <message>
        <source>Site gradient and temperature terms</source>
        <translation>场地梯度与温度项</translation>
    </message>
    <message>
        <source>The site&apos;s own gradient G_lab, constant in the lab frame (symmetric and traceless), estimated with the sensors from the logged attitudes; in the array frame of each sample it reads R^T G_lab R.</source>
        <translation>场地自身的梯度 G_lab 在实验室坐标系中为常量（对称且无迹），由记录的姿态与传感器一起估计；在每个样本的阵列坐标系中为 R^T G_lab R。</translation>
    </message>
    <message>
        <source>Temperature coefficients per sensor: Q(T) = Q + dQ/dT (T - T_ref)%1. The correction above holds at T_ref; every corrected output applies it at each sample&apos;s own temperature.</source>
        <translation>各传感器的温度系数：Q(T) = Q + dQ/dT (T - T_ref)%1。上面的校正在 T_ref 处成立；每个校正输出都按各样本自身的温度应用它。</translation>
    </message>
    <message>
        <source>, P(T) = P + dP/dT (T - T_ref)</source>
        <translation>，P(T) = P + dP/dT (T - T_ref)</translation>
    </message>
    <message>
        <source>C_T against temperature</source>
        <translation>C_T 随温度的变化</translation>
    </message>
    <message>
        <source>Each sample&apos;s C_T against its temperature: a drift the correction did not remove shows as a slope of the corrected points.</source>
        <translation>每个样本的 C_T 随其温度的变化：校正未消除的漂移表现为校正后各点的斜率。</translation>
    </message>
    <message>
        <source>The site&apos;s own gradient was estimated with the sensors (see Site gradient and temperature terms): C_T after correction is of the measured tensor minus the modelled site gradient.</source>
        <translation>场地自身的梯度已与传感器一起估计（见“场地梯度与温度项”）：校正后的 C_T 为测量张量减去模型化场地梯度后的值。</translation>
    </message>
    <message>
        <source>Three-axis magnetometer, one sensor</source>
        <translation>三轴磁强计，单个传感器</translation>
    </message>
    <message>
        <source>The log holds %1 samples, %2 of them used. The %3 model was fitted by the %4 pipeline%5: the length of the corrected reading, |P B + Q|, is fitted to the total field F, so | |B| - F | after correction measures what is left of the sensor&apos;s scale, non-orthogonality and offset errors. Its rotation is not observable from |B|.</source>
        <translation>日志共有 %1 个样本，其中 %2 个被使用。以 %4 流程拟合 %3 模型%5：将校正后读数的模长 |P B + Q| 拟合到总场 F，因此校正后的 | |B| - F | 衡量传感器标度、非正交和零偏误差的剩余部分。其旋转无法由 |B| 观测。</translation>
    </message>
    <message>
        <source>Distribution of | |B| - F |</source>
        <translation>| |B| - F | 的分布</translation>
    </message>
    <message>
        <source>Report date (UTC)</source>
        <translation>报告日期（UTC）</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Acquired (UTC)</source>
        <translation>采集时间（UTC）</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>Logged by</source>
        <translation>记录软件</translation>
    </message>
</context>
<context>
    <name>Results</name>
    <message>
        <source>.</source>
        <comment>full stop</comment>
        <translation>。</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>已校正</translation>
    </message>
    <message>
        <source>Not identifiable: do not use this calibration</source>
        <translation>不可辨识：请勿使用此校正</translation>
    </message>
    <message>
        <source>Not converged: do not use this calibration</source>
        <translation>未收敛：请勿使用此校正</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Calibration failed</source>
        <translation>校正失败</translation>
    </message>
    <message>
        <source>max %1, RMS %2, median %3, p95 %4 %5</source>
        <translation>最大 %1，均方根 %2，中位数 %3，p95 %4 %5</translation>
    </message>
    <message>
        <source>paper (sensors 3, 4 relative to 1, 2)</source>
        <translation>论文模型（传感器 3、4 相对于 1、2）</translation>
    </message>
    <message>
        <source>full (one orthogonal frame)</source>
        <translation>完整模型（统一正交坐标系）</translation>
    </message>
    <message>
        <source>scalar (one sensor)</source>
        <translation>标量模型（单传感器）</translation>
    </message>
    <message>
        <source>linear</source>
        <translation>线性</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt</source>
        <translation>Levenberg-Marquardt</translation>
    </message>
    <message>
        <source>DA-LM</source>
        <translation>DA-LM</translation>
    </message>
    <message>
        <source>tensor components</source>
        <translation>张量分量</translation>
    </message>
    <message>
        <source>C_T - c</source>
        <translation>C_T - c</translation>
    </message>
    <message>
        <source>I1 - c</source>
        <translation>I1 - c</translation>
    </message>
    <message>
        <source>total field |B| - F</source>
        <translation>总场 |B| - F</translation>
    </message>
    <message>
        <source> (requested: %1)</source>
        <translation>（请求：%1）</translation>
    </message>
    <message>
        <source>Pipeline: %1</source>
        <translation>流程：%1</translation>
    </message>
    <message>
        <source>Why: %1</source>
        <translation>原因：%1</translation>
    </message>
    <message>
        <source>Model: %1; objective: %2</source>
        <translation>模型：%1；目标：%2</translation>
    </message>
    <message>
        <source>Final cost %1; Jacobian condition number %2; noise sigma %3 %4</source>
        <translation>最终代价 %1；雅可比条件数 %2；噪声标准差 %3 %4</translation>
    </message>
    <message>
        <source>Estimated invariant constant c = %1</source>
        <translation>估计的不变量常数 c = %1</translation>
    </message>
    <message>
        <source>Samples: %1; seed: %2</source>
        <translation>样本：%1；种子：%2</translation>
    </message>
    <message>
        <source>%1 (residual: %2)</source>
        <translation>%1（残差：%2）</translation>
    </message>
    <message>
        <source>Model: %1; objective: %2; pipeline: %3</source>
        <translation>模型：%1；目标函数：%2；流程：%3</translation>
    </message>
    <message>
        <source>tensor entries</source>
        <translation>张量分量</translation>
    </message>
    <message>
        <source>C_T</source>
        <translation>C_T</translation>
    </message>
    <message>
        <source>I1</source>
        <translation>I1</translation>
    </message>
    <message>
        <source>Dragonfly</source>
        <translation>蜻蜓算法</translation>
    </message>
    <message>
        <source>covariance</source>
        <translation>协方差</translation>
    </message>
    <message>
        <source>Validation (%1 folds): %2.</source>
        <translation>验证（%1 折）：%2。</translation>
    </message>
    <message>
        <source>Made worse: do not use this calibration</source>
        <translation>变差：请勿使用此校正结果</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Samples: %1; seed: %2; wall time: %3</source>
        <translation>样本：%1；种子：%2；耗时：%3</translation>
    </message>
    <message>
        <source>Stage %1: %2, %3, cost %4 -&gt; %5, %6</source>
        <translation>阶段 %1：%2，%3，代价 %4 -&gt; %5，%6</translation>
    </message>
    <message>
        <source>under 0.1 ms</source>
        <translation>不到 0.1 毫秒</translation>
    </message>
    <message>
        <source>Stage %1: %2, %3, cost %4 -&gt; %5</source>
        <translation>阶段 %1：%2，%3，代价 %4 -&gt; %5</translation>
    </message>
    <message>
        <source>; finished</source>
        <translation>；完成</translation>
    </message>
    <message>
        <source>; stopped before converging</source>
        <translation>；未收敛即停止</translation>
    </message>
    <message>
        <source>Robust loss: %1, scaled by the MAD noise %2 %3</source>
        <translation>稳健损失：%1，按 MAD 噪声 %2 %3 缩放</translation>
    </message>
    <message>
        <source>Robust loss: none (least squares)</source>
        <translation>稳健损失：无（最小二乘）</translation>
    </message>
    <message>
        <source>Validation: %1 folds by attitude; in-sample RMS %2 %3, held out %4 %3</source>
        <translation>验证：按姿态分 %1 折；样本内均方根 %2 %3，留出 %4 %3</translation>
    </message>
    <message>
        <source>Validation: not run</source>
        <translation>验证：未运行</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Huber</source>
        <translation>Huber</translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation>Cauchy</translation>
    </message>
    <message>
        <source>recommended</source>
        <translation>推荐</translation>
    </message>
    <message>
        <source>per-sample C_T, as in the paper</source>
        <translation>逐样本 C_T，同论文</translation>
    </message>
    <message numerus="yes">
        <source>%n iteration(s)</source>
        <translation>
            <numerusform>%n 次迭代</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n evaluation(s)</source>
        <translation>
            <numerusform>%n 次求值</numerusform>
        </translation>
    </message>
    <message>
        <source>robust refit</source>
        <translation>稳健重拟合</translation>
    </message>
    <message>
        <source>Balance attitudes: equal attitude cells</source>
        <translation>姿态均衡：姿态单元等权</translation>
    </message>
    <message>
        <source>Balance attitudes: none</source>
        <translation>姿态均衡：无</translation>
    </message>
    <message>
        <source>Calibrated, above the noise floor</source>
        <translation>已校正，但高于噪声下限</translation>
    </message>
    <message>
        <source>Not identifiable</source>
        <translation>不可辨识</translation>
    </message>
    <message>
        <source>Not converged</source>
        <translation>未收敛</translation>
    </message>
    <message>
        <source>Made worse</source>
        <translation>变差</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Calibration of magnetic gradient tensor arrays.</source>
        <translation>磁梯度张量阵列校正。</translation>
    </message>
    <message>
        <source>Stream a simulated array.</source>
        <translation>播放模拟阵列数据流。</translation>
    </message>
    <message>
        <source>Interface language (en, zh_CN).</source>
        <translation>界面语言（en、zh_CN）。</translation>
    </message>
    <message>
        <source>A log file to open.</source>
        <translation>要打开的日志文件。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::AcqBanner</name>
    <message>
        <source>Dismiss</source>
        <translation>关闭</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::AcquisitionPanel</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Log %1</source>
        <translation>日志 %1</translation>
    </message>
    <message>
        <source>Could not open the log: %1</source>
        <translation>无法打开日志：%1</translation>
    </message>
    <message>
        <source>Open another log...</source>
        <translation>打开其他日志...</translation>
    </message>
    <message>
        <source>Demo (simulated array)</source>
        <translation>演示（模拟阵列）</translation>
    </message>
    <message>
        <source>Serial device</source>
        <translation>串口设备</translation>
    </message>
    <message>
        <source>Log file</source>
        <translation>日志文件</translation>
    </message>
    <message>
        <source>%1× real time</source>
        <translation>%1× 实时</translation>
    </message>
    <message>
        <source>two-pass rig</source>
        <translation>两次测量装置</translation>
    </message>
    <message>
        <source>Paper Table 1 errors, 100 Hz, turntable plan.</source>
        <translation>论文表 1 误差，100 Hz，转台计划。</translation>
    </message>
    <message>
        <source>Open a tensorcal log (or drop one on this window).</source>
        <translation>打开 tensorcal 日志（或拖放到此窗口）。</translation>
    </message>
    <message>
        <source>Start demo</source>
        <translation>启动演示</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>数据源：</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Open log...</source>
        <translation>打开日志...</translation>
    </message>
    <message>
        <source>&amp;Open log...</source>
        <translation>打开日志(&amp;O)...</translation>
    </message>
    <message>
        <source>Start &amp;demo</source>
        <translation>启动演示(&amp;D)</translation>
    </message>
    <message>
        <source>S&amp;top acquisition</source>
        <translation>停止采集(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Pause plots</source>
        <translation>暂停曲线(&amp;P)</translation>
    </message>
    <message>
        <source>No session journal (%1): samples are kept in memory only.</source>
        <translation>没有会话日志（%1）：样本仅保存在内存中。</translation>
    </message>
    <message>
        <source>Could not connect: %1</source>
        <translation>无法连接：%1</translation>
    </message>
    <message>
        <source>Retry</source>
        <translation>重试</translation>
    </message>
    <message>
        <source>Reconnect</source>
        <translation>重新连接</translation>
    </message>
    <message>
        <source>End session</source>
        <translation>结束会话</translation>
    </message>
    <message>
        <source>Loading %1: %p %</source>
        <translation>正在加载 %1：%p %</translation>
    </message>
    <message>
        <source>Open log</source>
        <translation>打开日志</translation>
    </message>
    <message>
        <source>tensorcal logs (*.csv *.log *.txt);;All files (*)</source>
        <translation>tensorcal 日志 (*.csv *.log *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>The session of %1 was not closed (the program ended unexpectedly). Its journal %2 (%3 kB) can be recovered.</source>
        <translation>%1 的会话未正常关闭（程序意外结束）。可以恢复其日志 %2（%3 kB）。</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>恢复</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>丢弃</translation>
    </message>
    <message>
        <source>Recovered %1</source>
        <translation>已恢复 %1</translation>
    </message>
    <message>
        <source>No source</source>
        <translation>无数据源</translation>
    </message>
    <message>
        <source>%1 samples/s</source>
        <translation>%1 样本/秒</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>%1 checksum errors</source>
        <translation>%1 个校验和错误</translation>
    </message>
    <message>
        <source>%1 sequence gaps (%2 missing)</source>
        <translation>%1 处序号间断（缺失 %2）</translation>
    </message>
    <message>
        <source>journal: %L1 rows on disk</source>
        <translation>日志：磁盘上 %L1 行</translation>
    </message>
    <message>
        <source>1 checksum error</source>
        <translation>1 个校验和错误</translation>
    </message>
    <message>
        <source>1 sequence gap (%1 missing)</source>
        <translation>1 处序号间断（缺失 %1）</translation>
    </message>
    <message>
        <source>ending the session</source>
        <translation>结束会话</translation>
    </message>
    <message>
        <source>starting the demo</source>
        <translation>启动演示</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>连接设备</translation>
    </message>
    <message>
        <source>opening %1</source>
        <translation>打开 %1</translation>
    </message>
    <message>
        <source>recovering the journal</source>
        <translation>恢复会话日志</translation>
    </message>
    <message>
        <source>Session journal: %1</source>
        <translation>会话日志：%1</translation>
    </message>
    <message numerus="yes">
        <source>%Ln sample(s)</source>
        <translation>
            <numerusform>%Ln 个样本</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n unreadable line(s)</source>
        <translation>
            <numerusform>%n 行无法读取</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>journal %1: %Ln row(s) on disk</source>
        <translation>
            <numerusform>会话日志 %1：已写入磁盘 %Ln 行</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln sample(s) not saved</source>
        <translation>
            <numerusform>%Ln 个样本未保存</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CalibApplyView</name>
    <message>
        <source>No calibration applied. Load a calibration file (File &gt; Load calibration...) or calibrate first.</source>
        <translation>未应用校正。请加载校正文件（文件 &gt; 加载校正文件...）或先进行校正。</translation>
    </message>
    <message>
        <source>Show the last</source>
        <translation>显示最近</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> 个样本</translation>
    </message>
    <message>
        <source>How many of the most recent samples the live plot shows.</source>
        <translation>实时曲线显示最近多少个样本。</translation>
    </message>
    <message>
        <source>C_T of the stream: raw and corrected</source>
        <translation>数据流的 C_T：原始与校正后</translation>
    </message>
    <message>
        <source>Could not load the calibration:</source>
        <translation>无法加载校正：</translation>
    </message>
    <message>
        <source>This file says its calibration is not identifiable.</source>
        <translation>该文件表明其校正不可辨识。</translation>
    </message>
    <message>
        <source>Applying &lt;b&gt;%1&lt;/b&gt; to the session&apos;s samples (live while acquiring).</source>
        <translation>正在将 &lt;b&gt;%1&lt;/b&gt; 应用于会话样本（采集时实时更新）。</translation>
    </message>
    <message>
        <source>No complete samples yet.</source>
        <translation>尚无完整样本。</translation>
    </message>
    <message>
        <source>Latest C_T: raw %1, corrected %2 nT/m.  RMS over the window: raw %3, corrected %4 nT/m.</source>
        <translation>最新 C_T：原始 %1，校正后 %2 nT/m。窗口内均方根：原始 %3，校正后 %4 nT/m。</translation>
    </message>
    <message>
        <source>Latest C_T (raw): %1 nT/m. No calibration applied.</source>
        <translation>最新 C_T（原始）：%1 nT/m。未应用校正。</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>原始</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>Each sample is corrected at its own temperature (terms about T_ref = %1 °C).</source>
        <translation>每个样本按其自身温度校正（温度项参考 T_ref = %1 °C）。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CalibSettingsWidget</name>
    <message>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <source>Paper (sensors 3, 4 relative to 1, 2)</source>
        <translation>论文（传感器 3、4 相对于 1、2）</translation>
    </message>
    <message>
        <source>Full (every sensor to one orthogonal frame)</source>
        <translation>完整（所有传感器到统一正交坐标系）</translation>
    </message>
    <message>
        <source>Scalar (one sensor against |B| = F)</source>
        <translation>标量（单传感器，|B| = F）</translation>
    </message>
    <message>
        <source>Paper: estimates P and Q of sensors 3 and 4 only (24 parameters), treating sensors 1 and 2 as references, as Li &amp; Zhang do.
Full: calibrates sensor 1 against the total field (|B| = F) and aligns sensors 2-4 to it, so every sensor ends in one orthogonal frame.</source>
        <translation>论文：仅估计传感器 3 和 4 的 P 和 Q（24 个参数），以传感器 1 和 2 为参考，与 Li &amp; Zhang 相同。
完整：用总场（|B| = F）校正传感器 1，并将传感器 2-4 对准它，使所有传感器处于统一的正交坐标系。</translation>
    </message>
    <message>
        <source>Error model</source>
        <translation>误差模型</translation>
    </message>
    <message>
        <source>Automatic (best for model and data)</source>
        <translation>自动（按模型和数据选最佳）</translation>
    </message>
    <message>
        <source>Tensor components (uniform field)</source>
        <translation>张量分量（均匀场）</translation>
    </message>
    <message>
        <source>C_T - c</source>
        <translation>C_T - c</translation>
    </message>
    <message>
        <source>Total field |B| - F</source>
        <translation>总场 |B| - F</translation>
    </message>
    <message>
        <source>Objective</source>
        <translation>目标函数</translation>
    </message>
    <message>
        <source>Uniform field (no gradient at the rotation site)</source>
        <translation>均匀场（旋转场地无梯度）</translation>
    </message>
    <message>
        <source>Checked: the invariants are 0 at every attitude (rotation far from magnetic objects).
Unchecked: the invariant constant c is estimated too, which is much harder to identify; the verdict will say so.</source>
        <translation>勾选：不变量在每个姿态下均为 0（在远离磁性物体处旋转）。
不勾选：同时估计不变量常数 c，这更难辨识；结论中会说明。</translation>
    </message>
    <message>
        <source>Solver</source>
        <translation>求解器</translation>
    </message>
    <message>
        <source>Linear (closed form)</source>
        <translation>线性（闭式解）</translation>
    </message>
    <message>
        <source>Levenberg-Marquardt from identity</source>
        <translation>从单位矩阵开始的 Levenberg-Marquardt</translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>流程</translation>
    </message>
    <message>
        <source>Dragonflies per iteration (DA-LM only). More explores better and costs proportionally more time.</source>
        <translation>每次迭代的蜻蜓数量（仅 DA-LM）。数量越多搜索越充分，耗时也成比例增加。</translation>
    </message>
    <message>
        <source>DA population</source>
        <translation>DA 种群规模</translation>
    </message>
    <message>
        <source>Dragonfly iterations (DA-LM only) before LM refines the best.</source>
        <translation>LM 精化最优解之前的蜻蜓算法迭代次数（仅 DA-LM）。</translation>
    </message>
    <message>
        <source>DA iterations</source>
        <translation>DA 迭代次数</translation>
    </message>
    <message>
        <source>Dragonfly search box for P: identity +- this value per entry. It must contain the truth (2 % scale error needs at least 0.02).</source>
        <translation>P 的蜻蜓搜索范围：每个元素为单位矩阵 ± 此值。范围必须包含真值（2% 的标度误差至少需要 0.02）。</translation>
    </message>
    <message>
        <source>DA bound on P (+-)</source>
        <translation>P 的 DA 范围 (±)</translation>
    </message>
    <message>
        <source> nT</source>
        <translation> nT</translation>
    </message>
    <message>
        <source>Dragonfly search box for the offsets Q, in nT. The paper&apos;s offsets of 114 nT need more than 100 nT.</source>
        <translation>零偏 Q 的蜻蜓搜索范围（nT）。论文中 114 nT 的零偏需要超过 100 nT 的范围。</translation>
    </message>
    <message>
        <source>DA bound on Q (+-)</source>
        <translation>Q 的 DA 范围 (±)</translation>
    </message>
    <message>
        <source>Random seed of the Dragonfly search: the same seed and data give the same result.</source>
        <translation>蜻蜓搜索的随机种子：相同的种子和数据给出相同的结果。</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <source>Maximum Levenberg-Marquardt iterations.</source>
        <translation>Levenberg-Marquardt 最大迭代次数。</translation>
    </message>
    <message>
        <source>LM iterations</source>
        <translation>LM 迭代次数</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>恢复默认值</translation>
    </message>
    <message>
        <source>Set every solver setting back to its default.</source>
        <translation>将所有求解器设置恢复为默认值。</translation>
    </message>
    <message>
        <source>C_T residual</source>
        <translation>C_T 残差</translation>
    </message>
    <message>
        <source>How the C_T objective is posed to Levenberg-Marquardt (C_T or automatic objective only).
Tensor entries: 7 squared tensor entries per sample; the same cost 1/2 sum C_T^2 and the same minimum, with a full-rank Gauss-Newton model, about 10 times faster.
Per sample C_T: the paper&apos;s literal residual, one C_T per sample, solved by an exact trust-region LM.
With the invariant constant c estimated (field not uniform) the residual is always per sample.</source>
        <translation>C_T 目标函数以何种残差交给 Levenberg-Marquardt（仅用于 C_T 或自动目标函数）。
张量分量：每个样本 7 个张量分量的平方；代价同为 1/2 sum C_T^2，极小点相同，高斯-牛顿模型满秩，约快 10 倍。
逐样本 C_T：论文原文的残差，每个样本一个 C_T，由精确的信赖域 LM 求解。
估计不变量常数 c 时（磁场不均匀），残差总是逐样本的。</translation>
    </message>
    <message>
        <source>Tensor entries (same cost, faster)</source>
        <translation>张量分量（代价相同，更快）</translation>
    </message>
    <message>
        <source>C_T</source>
        <translation>C_T</translation>
    </message>
    <message>
        <source>Huber (default)</source>
        <translation>Huber（默认）</translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation>Cauchy</translation>
    </message>
    <message>
        <source>None (least squares)</source>
        <translation>无（最小二乘）</translation>
    </message>
    <message>
        <source>Robust loss of the final fit, scaled by a MAD estimate of the noise: samples far beyond the noise (spikes, a knock) are down-weighted and counted as outliers.
Huber: down-weights gently. Cauchy: more strongly.
None: plain least squares, every sample weighs fully. The I1 objective is always least squares.</source>
        <translation>最终拟合的稳健损失，按噪声的 MAD 估计缩放：远超噪声的样本（尖峰、磕碰）被降权并计为离群点。
Huber：温和降权。Cauchy：降权更强。
无：普通最小二乘，每个样本全权重。I1 目标函数始终为最小二乘。</translation>
    </message>
    <message>
        <source>Robust loss</source>
        <translation>稳健损失</translation>
    </message>
    <message>
        <source>Off</source>
        <translation>关</translation>
    </message>
    <message>
        <source>Held-out validation: the attitudes are split into this many folds, each refit without one fold and checked on it, so the report can say whether the fit generalises (overfitting) and how far it is above the noise floor.
Off: no validation (faster on very long logs).</source>
        <translation>留出验证：将姿态分成这么多折，每次去掉一折重新拟合并在该折上检验，报告据此说明拟合能否推广（过拟合）以及高出噪声底多少。
关：不验证（很长的日志更快）。</translation>
    </message>
    <message>
        <source>Validation folds</source>
        <translation>验证折数</translation>
    </message>
    <message>
        <source>I1 - c (second invariant)</source>
        <translation>I1 - c（第二不变量）</translation>
    </message>
    <message>
        <source>I1 (second invariant)</source>
        <translation>I1（第二不变量）</translation>
    </message>
    <message>
        <source>Per-sample C_T (as in the paper; slower)</source>
        <translation>逐样本 C_T（同论文；较慢）</translation>
    </message>
    <message>
        <source>Recommended (most robust for the data)</source>
        <translation>推荐（对数据最稳健）</translation>
    </message>
    <message>
        <source>DA-LM (Dragonfly search, then LM)</source>
        <translation>DA-LM（先 Dragonfly 搜索，再 LM）</translation>
    </message>
    <message>
        <source>What the solver drives to zero for every sample.
Components: every tensor entry (uniform field only; smooth, reaches machine precision).
C_T - c: the tensor norm.
I1 - c: the second invariant, the paper&apos;s alternative; it has spurious minima and often stalls.
Total field: the scalar reference sensor against F.</source>
        <translation>求解器对每个样本要压到零的量。
分量：张量的每个元素（仅限均匀场；光滑，可达机器精度）。
C_T - c：张量范数。
I1 - c：第二不变量，论文的备选；存在伪极小值，常常停滞。
总场：标量参考传感器与 F 比较。</translation>
    </message>
    <message>
        <source>Recommended picks the most robust pipeline for the data and reports what it picked.
Linear: closed-form least squares (uniform field, components objective).
LM: local search from the identity.
DA-LM: a Dragonfly global search seeds LM, as in the paper (its Table 1 settings: with the per-sample C_T residual); slower.</source>
        <translation>推荐：为数据选择最稳健的流程并报告所选流程。
线性：闭式最小二乘（均匀场，分量目标）。
LM：从单位矩阵开始的局部搜索。
DA-LM：蜻蜓算法全局搜索为 LM 提供初值，与论文相同（论文表 1 设置：配合逐样本 C_T 残差）；较慢。</translation>
    </message>
    <message>
        <source>None (default)</source>
        <translation>无（默认）</translation>
    </message>
    <message>
        <source>Equal attitude cells</source>
        <translation>姿态单元等权</translation>
    </message>
    <message>
        <source>Balance attitudes</source>
        <translation>姿态均衡</translation>
    </message>
    <message>
        <source>Weigh each sample by 1 / (samples in its ~15 deg attitude cell), so a long dwell at one attitude (a warm-up) counts as much as one cell of the rotation.
None: every sample weighs the same. Cells applies to the components objective (default and linear pipelines), the scalar and the full model.</source>
        <translation>每个样本按 1 /（其约 15° 姿态单元内的样本数）加权，使在同一姿态的长时间停留（如预热）只相当于旋转中的一个单元。
无：每个样本权重相同。单元均衡适用于分量目标（默认和线性流程）、标量模型和完整模型。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CalibrationPanel</name>
    <message>
        <source>Calibrate</source>
        <translation>校正</translation>
    </message>
    <message>
        <source>Calibrate the session&apos;s samples with these settings (Ctrl+K).</source>
        <translation>用这些设置校正会话样本（Ctrl+K）。</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Stop the running calibration (Esc); the previous result is kept.</source>
        <translation>停止正在运行的校正（Esc）；保留先前的结果。</translation>
    </message>
    <message>
        <source>Idle.</source>
        <translation>空闲。</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Compare pipelines</source>
        <translation>流程比较</translation>
    </message>
    <message>
        <source>Apply to stream</source>
        <translation>应用于数据流</translation>
    </message>
    <message>
        <source>&amp;Calibrate</source>
        <translation>校正(&amp;C)</translation>
    </message>
    <message>
        <source>Cancel calibration</source>
        <translation>取消校正</translation>
    </message>
    <message>
        <source>Compare &amp;pipelines</source>
        <translation>比较流程(&amp;P)</translation>
    </message>
    <message>
        <source>Load &amp;calibration file...</source>
        <translation>加载校正文件(&amp;C)...</translation>
    </message>
    <message>
        <source>&amp;Export calibration (JSON)...</source>
        <translation>导出校正 (JSON)(&amp;E)...</translation>
    </message>
    <message>
        <source>Export corrected &amp;log (CSV, XYZ)...</source>
        <translation>导出校正后日志 (CSV, XYZ)(&amp;L)...</translation>
    </message>
    <message>
        <source>Export &amp;report (PDF)...</source>
        <translation>导出报告 (PDF)(&amp;R)...</translation>
    </message>
    <message>
        <source>Export &amp;plot (PNG, SVG, PDF)...</source>
        <translation>导出图表 (PNG, SVG, PDF)(&amp;P)...</translation>
    </message>
    <message>
        <source>No samples: connect a device, open a log, or start the demo.</source>
        <translation>没有样本：请连接设备、打开日志或启动演示。</translation>
    </message>
    <message>
        <source>Invalid settings: %1</source>
        <translation>设置无效：%1</translation>
    </message>
    <message>
        <source>Cancelling ...</source>
        <translation>正在取消 ...</translation>
    </message>
    <message>
        <source>%1: iteration %2</source>
        <translation>%1：第 %2 次迭代</translation>
    </message>
    <message>
        <source> of %1</source>
        <translation> / %1</translation>
    </message>
    <message>
        <source>, best cost %1</source>
        <translation>，最佳代价 %1</translation>
    </message>
    <message>
        <source>Failed.</source>
        <translation>失败。</translation>
    </message>
    <message>
        <source>Calibration failed: %1</source>
        <translation>校正失败：%1</translation>
    </message>
    <message>
        <source>Finished in %1 ms: %2</source>
        <translation>用时 %1 ms 完成：%2</translation>
    </message>
    <message>
        <source>Finished in %1 s: %2</source>
        <translation>用时 %1 s 完成：%2</translation>
    </message>
    <message>
        <source>the latest calibration</source>
        <translation>最新校正</translation>
    </message>
    <message>
        <source>&lt;b&gt;No data.&lt;/b&gt;</source>
        <translation>&lt;b&gt;无数据。&lt;/b&gt;</translation>
    </message>
    <message>
        <source>the live session</source>
        <translation>实时会话</translation>
    </message>
    <message>
        <source>There is no calibration yet: press Calibrate first.</source>
        <translation>尚无校正：请先按“校正”。</translation>
    </message>
    <message>
        <source>live session</source>
        <translation>实时会话</translation>
    </message>
    <message>
        <source>Calibration (*.json)</source>
        <translation>校正文件 (*.json)</translation>
    </message>
    <message>
        <source>Log (*.csv)</source>
        <translation>日志 (*.csv)</translation>
    </message>
    <message>
        <source>Geosoft XYZ (*.xyz)</source>
        <translation>Geosoft XYZ (*.xyz)</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF 报告 (*.pdf)</translation>
    </message>
    <message>
        <source>Image (*.png);;Vector image (*.svg);;PDF (*.pdf)</source>
        <translation>图像 (*.png);;矢量图像 (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>已写入 %1</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>导出失败：%1</translation>
    </message>
    <message>
        <source>Load calibration</source>
        <translation>加载校正</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Prepare data</source>
        <translation>数据准备</translation>
    </message>
    <message>
        <source>The site gradient and the temperature term go with the paper model in a field whose gradient they model: choose the paper model and a uniform field, or set the site terms off.</source>
        <translation>场地梯度和温度项需配合论文模型，并在其所建模梯度的场中使用：请选择论文模型和均匀场，或关闭场地项。</translation>
    </message>
    <message>
        <source>the session</source>
        <translation>本会话</translation>
    </message>
    <message>
        <source>Cannot calibrate with the site terms: %1</source>
        <translation>无法带场地项校准：%1</translation>
    </message>
    <message>
        <source>Cancelled after %1 s (stopped %2 ms after Cancel); the previous calibration is kept.</source>
        <translation>已在 %1 秒后取消（按下取消后 %2 毫秒停止）；保留之前的校正结果。</translation>
    </message>
    <message>
        <source>Cancelled after %1 s (stopped %2 ms after Cancel); there is no calibration yet.</source>
        <translation>已在 %1 秒后取消（按下取消后 %2 毫秒停止）；尚无校正结果。</translation>
    </message>
    <message>
        <source>One sensor in this log: the error model is set to scalar (|B| = F), the one that applies to a single sensor.</source>
        <translation>此日志只有一个传感器：误差模型已设为标量（|B| = F），这是单个传感器适用的模型。</translation>
    </message>
    <message>
        <source>Finished in %1: %2</source>
        <translation>用时 %1 完成：%2</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%Ln sample(s)&lt;/b&gt; from %1</source>
        <translation>
            <numerusform>&lt;b&gt;%Ln 个样本&lt;/b&gt;，来自 %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Starting on %Ln sample(s) ...</source>
        <translation>
            <numerusform>开始处理 %Ln 个样本 ...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>New data since the last calibration (%Ln more sample(s)): press Calibrate to include them.</source>
        <translation>
            <numerusform>自上次校正以来有新数据（多 %Ln 个样本）：按“校正”将其纳入。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>None of the %Ln sample(s) has every sensor measured: nothing to calibrate.</source>
        <translation>
            <numerusform>%Ln 个样本中没有一个测量了所有传感器：无法校正。</numerusform>
        </translation>
    </message>
    <message>
        <source>This result is not calibrated (%1). Export it anyway?</source>
        <translation>此结果未完成校正（%1）。仍要导出吗？</translation>
    </message>
    <message>
        <source>Export anyway</source>
        <translation>仍然导出</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CompareView</name>
    <message>
        <source>Run comparison</source>
        <translation>运行比较</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Compare what each pipeline buys on the current data.</source>
        <translation>比较各流程在当前数据上的效果。</translation>
    </message>
    <message>
        <source>Case</source>
        <translation>方案</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#b3261e&apos;&gt;No complete samples: acquire or open a log first.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#b3261e&apos;&gt;没有完整样本：请先采集或打开日志。&lt;/span&gt;</translation>
    </message>
    <message>
        <source>before</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>Comparison cancelled.</source>
        <translation>比较已取消。</translation>
    </message>
    <message>
        <source>Running %1 of %2: %3 ...</source>
        <translation>正在运行第 %1/%2 个：%3 ...</translation>
    </message>
    <message>
        <source>Final cost %1 (%2)</source>
        <translation>最终代价 %1（%2）</translation>
    </message>
    <message>
        <source>n/d</source>
        <translation>未确定</translation>
    </message>
    <message>
        <source>Cases with the same C_T statistics reached the same minimum; their curves coincide (dashed and dotted on top).</source>
        <translation>C_T 统计相同的方案达到了同一极小点；它们的曲线重合（虚线和点线在上层）。</translation>
    </message>
    <message>
        <source>per sample</source>
        <translation>逐样本</translation>
    </message>
    <message>
        <source>entries</source>
        <translation>张量分量</translation>
    </message>
    <message>
        <source>The site gradient and temperature terms the case ran with. The cases take Calibrate&apos;s site settings where their objective can carry them.</source>
        <translation>此情形运行时所用的场地梯度与温度项。目标函数能包含场地项的情形沿用“校正”的场地设置。</translation>
    </message>
    <message>
        <source>Paper, Table 1 settings: DA-LM on per-sample C_T</source>
        <translation>论文表 1 设置：DA-LM，逐样本 C_T</translation>
    </message>
    <message>
        <source>DA-LM on I1 (second invariant)</source>
        <translation>DA-LM，I1（第二不变量）</translation>
    </message>
    <message>
        <source>DA-LM on C_T tensor entries (same cost, faster)</source>
        <translation>DA-LM，C_T 张量元素（代价相同，更快）</translation>
    </message>
    <message>
        <source>Recommended (most robust for the data)</source>
        <translation>推荐（对数据最稳健）</translation>
    </message>
    <message>
        <source>The invariant objectives cannot carry the site terms (a constant gradient has a constant C_T): this case runs without them.</source>
        <translation>不变量目标函数无法包含场地项（恒定梯度的 C_T 为常数）：此情形不含场地项运行。</translation>
    </message>
    <message>
        <source>Recommended, without the site terms</source>
        <translation>推荐，不含场地项</translation>
    </message>
    <message>
        <source>The recommended pipeline without Calibrate&apos;s site terms, for what they buy.</source>
        <translation>不含“校正”页场地项的推荐流程，用于看出场地项的作用。</translation>
    </message>
    <message>
        <source>Recommended, with the site terms (as Calibrate)</source>
        <translation>推荐，含场地项（同“校正”页）</translation>
    </message>
    <message>
        <source>Calibrate the same data four ways, one after another: the paper&apos;s Table 1 settings (DA-LM on per-sample C_T), DA-LM on I1, DA-LM on the C_T tensor entries, and the recommended pipeline. The Dragonfly and LM settings are the Calibrate tab&apos;s.</source>
        <translation>依次用四种方式校正同一数据：论文表 1 设置（DA-LM，逐样本 C_T）、DA-LM 于 I1、DA-LM 于 C_T 张量元素，以及推荐流程。Dragonfly 和 LM 设置取自“校正”页。</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n pipeline(s)</source>
        <translation>
            <numerusform>完成：%n 个流程</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>on %n sample(s).</source>
        <translation>
            <numerusform>共 %n 个样本。</numerusform>
        </translation>
    </message>
    <message>
        <source>Pipeline</source>
        <translation>流程</translation>
    </message>
    <message>
        <source>C_T max,
RMS (nT/m)</source>
        <translation>C_T 最大值、
RMS (nT/m)</translation>
    </message>
    <message>
        <source>Largest sd
P, Q (nT)</source>
        <translation>最大标准差
P、Q (nT)</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>场地</translation>
    </message>
    <message>
        <source>What the case runs; the cost it reached is in each row's tooltip.</source>
        <translation>方案所运行的内容；其达到的代价见各行的提示。</translation>
    </message>
    <message>
        <source>The pipeline used, over the objective and the C_T residual (per sample, or the tensor's entries).</source>
        <translation>所用流程，其下为目标函数与 C_T 残差（逐样本或张量元素）。</translation>
    </message>
    <message>
        <source>Whether the fit is a calibration: a red row is not, whatever its numbers.</source>
        <translation>拟合是否构成一次校正：红色行不是，无论其数值如何。</translation>
    </message>
    <message>
        <source>C_T after the case's calibration, nT/m: the largest over the samples, and the RMS.</source>
        <translation>该方案校正后的 C_T（nT/m）：样本中的最大值与 RMS。</translation>
    </message>
    <message>
        <source>Largest standard deviation of an estimated P entry (dimensionless), and of an offset Q (nT).</source>
        <translation>估计的 P 元素的最大标准差（无量纲），以及零偏 Q 的最大标准差（nT）。</translation>
    </message>
    <message>
        <source>Wall time of the case, in ms.</source>
        <translation>该方案的耗时，单位 ms。</translation>
    </message>
    <message>
        <source>Site terms as in Calibrate: %1; the invariant-objective cases ran without them (see the Site column).</source>
        <translation>场地项同“校正”：%1；不变量目标函数的情形不含场地项运行（见“场地”列）。</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::ConvergencePlot</name>
    <message>
        <source>Convergence</source>
        <translation>收敛过程</translation>
    </message>
    <message>
        <source>solver step</source>
        <translation>求解步</translation>
    </message>
    <message>
        <source>cost</source>
        <translation>代价</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::CoverageMapView</name>
    <message>
        <source>0°</source>
        <translation>0°</translation>
    </message>
    <message>
        <source>0° (+x)</source>
        <translation>0°（+x）</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::DemoSource</name>
    <message>
        <source>Demo: simulated array, paper Table 1 errors, %1 Hz</source>
        <translation>演示：模拟阵列，论文表 1 误差，%1 Hz</translation>
    </message>
    <message>
        <source>Demo rate must be in (0, 10000] Hz.</source>
        <translation>演示速率必须在 (0, 10000] Hz 之间。</translation>
    </message>
    <message>
        <source>Demo finished: %1 samples, all %2 turntable steps.</source>
        <translation>演示结束：%1 个样本，全部 %2 个转台步。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::GuidePanel</name>
    <message>
        <source>One pass: four sensors</source>
        <translation>单次：四个传感器</translation>
    </message>
    <message>
        <source>Two-pass rig: 1 &amp; 3, then 2 &amp; 4</source>
        <translation>两次装置：先 1 和 3，再 2 和 4</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>%v / %m 步</translation>
    </message>
    <message>
        <source>Waiting for data.</source>
        <translation>等待数据。</translation>
    </message>
    <message>
        <source>Array still for %1 s.</source>
        <translation>阵列已静止 %1 秒。</translation>
    </message>
    <message>
        <source>Still means within the noise (%1 nT) for %2 samples (%3 s at %4 Hz).</source>
        <translation>静止指连续 %2 个样本（%4 Hz 下 %3 秒）在噪声（%1 nT）以内。</translation>
    </message>
    <message>
        <source>Array moving.</source>
        <translation>阵列正在移动。</translation>
    </message>
    <message>
        <source>Pass A: %1, pass B: %2 orientations (%3 paired).</source>
        <translation>A 次：%1，B 次：%2 个姿态（%3 个配对）。</translation>
    </message>
    <message>
        <source>Reached by turning about x: %1, y: %2, z: %3.</source>
        <translation>绕 x 轴：%1，绕 y 轴：%2，绕 z 轴：%3。</translation>
    </message>
    <message>
        <source>%1 of %2 equal-area cells hold a direction (%3 %).</source>
        <translation>%2 个等面积单元中有 %1 个包含方向（%3 %）。</translation>
    </message>
    <message>
        <source>Attitude coverage: field direction in the array frame (azimuth, elevation)</source>
        <translation>姿态覆盖：阵列坐标系中的磁场方向（方位角，仰角）</translation>
    </message>
    <message>
        <source>Load plan...</source>
        <translation>加载计划...</translation>
    </message>
    <message>
        <source>A custom turntable plan from a plan file (see the manual).</source>
        <translation>从计划文件加载自定义转台计划（见手册）。</translation>
    </message>
    <message>
        <source>Default plan</source>
        <translation>默认计划</translation>
    </message>
    <message>
        <source>Load plan</source>
        <translation>加载计划</translation>
    </message>
    <message>
        <source>Plan files (*.plan *.txt);;All files (*)</source>
        <translation>计划文件 (*.plan *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>No hold yet: orientations are counted as the array turns.</source>
        <translation>尚无静止保持：姿态在阵列转动时计数。</translation>
    </message>
    <message>
        <source>Attitude coverage</source>
        <translation>姿态覆盖</translation>
    </message>
    <message>
        <source>The field direction in the array frame (azimuth, elevation).</source>
        <translation>阵列坐标系中的磁场方向（方位角、仰角）。</translation>
    </message>
    <message>
        <source>Repeat the rotation at another temperature</source>
        <translation>在另一温度下重复旋转</translation>
    </message>
    <message>
        <source>Follow the plan once more after the array has warmed or cooled: with both rotations the temperature term (Calibrate &gt; Site) can tell the offsets&apos; drift from the offsets.</source>
        <translation>待阵列升温或降温后再按计划旋转一次：有了两次旋转，温度项（校正 &gt; 场地）才能把零偏的漂移与零偏本身区分开。</translation>
    </message>
    <message numerus="yes">
        <source>Plan: the default turntable plan, %n step(s).</source>
        <translation>
            <numerusform>计划：默认转台计划，共 %n 步。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Plan: %1, %n step(s).</source>
        <translation>
            <numerusform>计划：%1，共 %n 步。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n orientation(s): %1 held still, %2 swept while turning.</source>
        <translation>
            <numerusform>%n 个姿态：%1 个静止保持，%2 个转动中扫过。</numerusform>
        </translation>
    </message>
    <message>
        <source>One sensor: attitudes over the whole sphere</source>
        <translation>单传感器：姿态遍及整个球面</translation>
    </message>
    <message>
        <source>A one-sensor log has no gradient tensor: only the scalar calibration (|B| = F) applies, one pass.</source>
        <translation>单传感器日志没有梯度张量：只适用标量校准（|B| = F），一遍完成。</translation>
    </message>
    <message numerus="yes">
        <source>Plan: the one-sensor plan, the field over the whole sphere for the scalar calibration, %n step(s).</source>
        <translation>
            <numerusform>计划：单传感器计划，标量校准所需的磁场方向遍及整个球面，共 %n 步。</numerusform>
        </translation>
    </message>
    <message>
        <source>A hold records a step within %1° of its attitude.</source>
        <translation>静止时的姿态与某一步的姿态相差 %1° 以内，即记录该步。</translation>
    </message>
    <message>
        <source>Extra orientations, matching no step of the plan: %1.</source>
        <translation>额外姿态（不符合计划中的任何一步）：%1。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::HistogramPlot</name>
    <message>
        <source>Distribution</source>
        <translation>分布</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>before</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>after</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>Distribution of %1</source>
        <translation>%1 的分布</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::InvariantPlot</name>
    <message>
        <source>Invariant per sample</source>
        <translation>各样本的不变量</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>样本</translation>
    </message>
    <message>
        <source>before</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>after</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>%1 per sample, before and after correction</source>
        <translation>各样本的 %1，校正前后</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::LivePlot</name>
    <message>
        <source>10 s</source>
        <translation>10 秒</translation>
    </message>
    <message>
        <source>30 s</source>
        <translation>30 秒</translation>
    </message>
    <message>
        <source>1 min</source>
        <translation>1 分钟</translation>
    </message>
    <message>
        <source>5 min</source>
        <translation>5 分钟</translation>
    </message>
    <message>
        <source>All</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>Sensor %1</source>
        <translation>传感器 %1</translation>
    </message>
    <message>
        <source>C_T only</source>
        <translation>仅 C_T</translation>
    </message>
    <message>
        <source>C_T and I1</source>
        <translation>C_T 和 I1</translation>
    </message>
    <message>
        <source>C_T and I2</source>
        <translation>C_T 和 I2</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Freeze the view (acquisition continues). Zooming or panning pauses too; press again to follow the live data.</source>
        <translation>冻结视图（采集继续）。缩放或平移也会暂停；再次按下以跟随实时数据。</translation>
    </message>
    <message>
        <source>Autoscale</source>
        <translation>自动缩放</translation>
    </message>
    <message>
        <source>Fit the vertical axes to the visible data again.</source>
        <translation>重新使纵轴适应可见数据。</translation>
    </message>
    <message>
        <source>Window:</source>
        <translation>窗口：</translation>
    </message>
    <message>
        <source>Components of:</source>
        <translation>分量：</translation>
    </message>
    <message>
        <source>B (nT)</source>
        <translation>B (nT)</translation>
    </message>
    <message>
        <source>|B| (nT)</source>
        <translation>|B| (nT)</translation>
    </message>
    <message>
        <source>C_T (nT/m)</source>
        <translation>C_T (nT/m)</translation>
    </message>
    <message>
        <source>I1 ((nT/m)²)</source>
        <translation>I1 ((nT/m)²)</translation>
    </message>
    <message>
        <source>|B%1|</source>
        <translation>|B%1|</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>I2 ((nT/m)³)</source>
        <translation>I2 ((nT/m)³)</translation>
    </message>
    <message>
        <source>%1 ms/frame</source>
        <translation>%1 ms/帧</translation>
    </message>
    <message>
        <source>Raw</source>
        <translation>原始</translation>
    </message>
    <message>
        <source>Corrected</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>Raw readings, or readings corrected with the latest calibration: all three plots show the same.</source>
        <translation>原始读数，或用最新校正结果校正后的读数：三幅图显示相同的选择。</translation>
    </message>
    <message>
        <source>Whose components the top plot shows.</source>
        <translation>上图显示哪个传感器的分量。</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>raw</source>
        <translation>原始</translation>
    </message>
    <message>
        <source>B (nT), %1</source>
        <translation>B (nT)，%1</translation>
    </message>
    <message>
        <source>|B| (nT), %1</source>
        <translation>|B| (nT)，%1</translation>
    </message>
    <message>
        <source>C_T (nT/m), %1</source>
        <translation>C_T (nT/m)，%1</translation>
    </message>
    <message>
        <source>C_T %1</source>
        <translation>C_T %1</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::LogLoader</name>
    <message>
        <source>Loading %1 was cancelled.</source>
        <translation>已取消加载 %1。</translation>
    </message>
    <message>
        <source>1 unreadable row skipped: %1 (%2).</source>
        <translation>跳过了 1 个无法读取的行：%1（%2）。</translation>
    </message>
    <message>
        <source>%1 unreadable rows skipped: %2 (first: %3).</source>
        <translation>跳过了 %1 个无法读取的行：%2（第一个：%3）。</translation>
    </message>
    <message>
        <source>%1 is not a TensorCal log, and reading it as another program's CSV failed: %2. Name its columns, unit or rate with: tensorcal-cli import FILE --field X,Y,Z --unit uT --rate-Hz 100 -o log.csv</source>
        <translation>%1 不是 TensorCal 日志，按其他程序的 CSV 读取也失败：%2。请用以下命令指明列、单位或采样率：tensorcal-cli import FILE --field X,Y,Z --unit uT --rate-Hz 100 -o log.csv</translation>
    </message>
    <message>
        <source>Imported from another program's CSV: %1.</source>
        <translation>已从其他程序的 CSV 导入：%1。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::MainWindow</name>
    <message>
        <source>TensorCal</source>
        <translation>TensorCal</translation>
    </message>
    <message>
        <source>1  Acquire</source>
        <translation>1  采集</translation>
    </message>
    <message>
        <source>2  Calibrate</source>
        <translation>2  校正</translation>
    </message>
    <message>
        <source>3  Positioning</source>
        <translation>3  定位</translation>
    </message>
    <message>
        <source>Connect a device, open a log, or start the demo.</source>
        <translation>连接设备、打开日志或启动演示。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About TensorCal</source>
        <translation>关于 TensorCal(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>About TensorCal</source>
        <translation>关于 TensorCal</translation>
    </message>
    <message>
        <source>&lt;b&gt;TensorCal %1&lt;/b&gt;&lt;p&gt;Calibration of cross-shaped magnetic gradient tensor arrays: DA-LM (Li &amp;amp; Zhang) and better.&lt;/p&gt;</source>
        <translation>&lt;b&gt;TensorCal %1&lt;/b&gt;&lt;p&gt;十字形磁梯度张量阵列校正：DA-LM（Li &amp;amp; Zhang）及更优方法。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>手册(&amp;M)</translation>
    </message>
    <message>
        <source>quitting</source>
        <translation>退出</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::OverlayPlot</name>
    <message>
        <source>C_T after each pipeline</source>
        <translation>各流程校正后的 C_T</translation>
    </message>
    <message>
        <source>sample</source>
        <translation>样本</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::ParamTable</name>
    <message>
        <source>No calibration yet.</source>
        <translation>尚无校正。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Correction B = P B_m + Q&lt;/b&gt; (value ± standard deviation)</source>
        <translation>&lt;b&gt;校正 B = P B_m + Q&lt;/b&gt;（值 ± 标准差）</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>项</translation>
    </message>
    <message>
        <source>x / column 1</source>
        <translation>x / 第 1 列</translation>
    </message>
    <message>
        <source>y / column 2</source>
        <translation>y / 第 2 列</translation>
    </message>
    <message>
        <source>z / column 3</source>
        <translation>z / 第 3 列</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <source>2</source>
        <translation>2</translation>
    </message>
    <message>
        <source>3</source>
        <translation>3</translation>
    </message>
    <message>
        <source>No parameters: %1</source>
        <translation>无参数：%1</translation>
    </message>
    <message>
        <source>Estimated parameters.</source>
        <translation>估计参数。</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#b3261e&apos;&gt;&lt;b&gt;%1.&lt;/b&gt; The values below are what the solver reached, not a calibration.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#b3261e&apos;&gt;&lt;b&gt;%1。&lt;/b&gt;以下数值只是求解器到达的结果，不是校正。&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Reference sensors (identity): %1.</source>
        <translation>参考传感器（单位矩阵）：%1。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Physical errors&lt;/b&gt; (from P = (T L A)&lt;sup&gt;-1&lt;/sup&gt;, Q = -P B&lt;sub&gt;0&lt;/sub&gt;; ± first-order sd, entries taken as independent)</source>
        <translation>&lt;b&gt;物理误差&lt;/b&gt;（由 P = (T L A)&lt;sup&gt;-1&lt;/sup&gt;、Q = -P B&lt;sub&gt;0&lt;/sub&gt; 得到；± 为一阶标准差，假定各元素相互独立）</translation>
    </message>
    <message>
        <source>&lt;b&gt;Site terms&lt;/b&gt;: the site gradient G_lab in the lab frame and the temperature coefficients about T_ref (value ± standard deviation)</source>
        <translation>&lt;b&gt;场地项&lt;/b&gt;：实验室坐标系中的场地梯度 G_lab，以及以 T_ref 为参考的温度系数（值 ± 标准差）</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::PositioningPanel</name>
    <message>
        <source>Simulate Table 2 target</source>
        <translation>模拟表 2 目标</translation>
    </message>
    <message>
        <source>The paper&apos;s Table 2 case: 2 A m^2 at (1.25, 1.285, -0.75) m, moment +z, Table 1 errors on sensors 3 and 4, 0.05 nT noise</source>
        <translation>论文表 2 算例：2 A m^2 位于 (1.25, 1.285, -0.75) m，磁矩 +z，传感器 3 和 4 带表 1 误差，噪声 0.05 nT</translation>
    </message>
    <message>
        <source>Locate in session data</source>
        <translation>在会话数据中定位</translation>
    </message>
    <message>
        <source>Target rows (segment &quot;target&quot;, or every row) of the session&apos;s log, with the session&apos;s calibration applied</source>
        <translation>会话日志中的目标行（segment 为 &quot;target&quot; 或所有行），并应用会话的校正</translation>
    </message>
    <message>
        <source>Dipole fit (12 components)</source>
        <translation>偶极子拟合（12 个分量）</translation>
    </message>
    <message>
        <source>Closed form (Euler)</source>
        <translation>闭式解（欧拉）</translation>
    </message>
    <message>
        <source>Background: subtract the log&apos;s when present</source>
        <translation>背景：若日志中有则扣除</translation>
    </message>
    <message>
        <source>Background: ignore the log, fit a uniform field</source>
        <translation>背景：忽略日志，拟合均匀场</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>方法：</translation>
    </message>
    <message>
        <source>Simulate the Table 2 target, or locate a target in the session&apos;s log (array static).</source>
        <translation>模拟表 2 目标，或在会话日志中定位目标（阵列静止）。</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>simulation</source>
        <translation>模拟</translation>
    </message>
    <message>
        <source>The calibration changed: locate again to see its effect.</source>
        <translation>校正已更改：请重新定位以查看其效果。</translation>
    </message>
    <message>
        <source>Simulate Table 2 &amp;target</source>
        <translation>模拟表 2 目标(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Locate target</source>
        <translation>定位目标(&amp;L)</translation>
    </message>
    <message>
        <source>The session holds no samples: open a target log or simulate.</source>
        <translation>会话中没有样本：请打开目标日志或进行模拟。</translation>
    </message>
    <message>
        <source>A positioning job is running.</source>
        <translation>定位任务正在运行。</translation>
    </message>
    <message>
        <source>Locating (%1)...</source>
        <translation>正在定位（%1）...</translation>
    </message>
    <message>
        <source>Located (%1): %2 target and %3 background samples.</source>
        <translation>已定位（%1）：%2 个目标样本和 %3 个背景样本。</translation>
    </message>
    <message>
        <source>before: %1</source>
        <translation>校正前：%1</translation>
    </message>
    <message>
        <source>after: %1</source>
        <translation>校正后：%1</translation>
    </message>
    <message>
        <source>No target found in %1: the data hold no magnetic anomaly above the noise (the fit puts it %2 m away, give or take %3 m). Record with the target near the array, or mark target and background segments.</source>
        <translation>在 %1 中未找到目标：数据中没有高于噪声的磁异常（拟合给出的距离为 %2 m，误差约 %3 m）。请在目标靠近阵列时记录，或标记目标段和背景段。</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::PositioningView</name>
    <message>
        <source>No positioning result yet: locate the target in the session&apos;s data, or simulate the paper&apos;s Table 2 target.</source>
        <translation>尚无定位结果：请在会话数据中定位目标，或模拟论文表 2 目标。</translation>
    </message>
    <message>
        <source>distance error %1: %2 m</source>
        <translation>距离误差 %1：%2 m</translation>
    </message>
    <message>
        <source>before</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>uncorrected</source>
        <translation>未校正</translation>
    </message>
    <message>
        <source>after: %1 m</source>
        <translation>校正后：%1 m</translation>
    </message>
    <message>
        <source>|m| = %1 A m^2 at %2 m</source>
        <translation>|m| = %1 A m^2，位于 %2 m</translation>
    </message>
    <message>
        <source>Plan (x-y), seen from above</source>
        <translation>平面图 (x-y)，俯视</translation>
    </message>
    <message>
        <source>Elevation (x-z), seen from -y</source>
        <translation>立面图 (x-z)，从 -y 方向看</translation>
    </message>
    <message>
        <source>%1 (m)</source>
        <translation>%1 (m)</translation>
    </message>
    <message>
        <source>uncorrected: (%1, %2) off scale</source>
        <translation>未校正：(%1, %2) 超出范围</translation>
    </message>
    <message>
        <source>x  before correction</source>
        <translation>x  校正前</translation>
    </message>
    <message>
        <source>x  uncorrected</source>
        <translation>x  未校正</translation>
    </message>
    <message>
        <source>o  after correction</source>
        <translation>o  校正后</translation>
    </message>
    <message>
        <source>&lt;&gt; true position</source>
        <translation>&lt;&gt; 真实位置</translation>
    </message>
    <message>
        <source>shaded: 95 % ellipse</source>
        <translation>阴影：95 % 置信椭圆</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::ResultsView</name>
    <message>
        <source>Invariant:</source>
        <translation>不变量：</translation>
    </message>
    <message>
        <source>C_T (tensor norm)</source>
        <translation>C_T（张量范数）</translation>
    </message>
    <message>
        <source>|I1| (second invariant)</source>
        <translation>|I1|（第二不变量）</translation>
    </message>
    <message>
        <source>|I2| (determinant)</source>
        <translation>|I2|（行列式）</translation>
    </message>
    <message>
        <source>Which rotation invariant to plot. In a uniform field all are 0 for a perfectly calibrated array.</source>
        <translation>要绘制的旋转不变量。在均匀场中，完美校正的阵列所有不变量均为 0。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Solver summary&lt;/b&gt;</source>
        <translation>&lt;b&gt;求解器摘要&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;No calibration yet.&lt;/b&gt; Acquire or open a log, then press Calibrate (Ctrl+K).</source>
        <translation>&lt;b&gt;尚无校正。&lt;/b&gt;请采集或打开日志，然后按“校正”（Ctrl+K）。</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n 个样本</numerusform>
        </translation>
    </message>
    <message>
        <source>before</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>after</source>
        <translation>校正后</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>均方根</translation>
    </message>
    <message>
        <source>median</source>
        <translation>中位数</translation>
    </message>
    <message>
        <source>95th percentile</source>
        <translation>95 百分位</translation>
    </message>
    <message>
        <source>RMS reduced by a factor of %1.</source>
        <translation>均方根降低到原来的 1/%1。</translation>
    </message>
    <message>
        <source>Total field error | |B| - F |: before %1, after %2</source>
        <translation>总场误差 | |B| - F |：校正前 %1，校正后 %2</translation>
    </message>
    <message>
        <source>No warnings.</source>
        <translation>无警告。</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Distribution</source>
        <translation>分布</translation>
    </message>
    <message>
        <source>Against temperature</source>
        <translation>随温度变化</translation>
    </message>
    <message>
        <source>C_T of each sample against its temperature (logs with temp_C or temp1_C..temp4_C).</source>
        <translation>每个样本的 C_T 随其温度的变化（适用于含 temp_C 或 temp1_C..temp4_C 的日志）。</translation>
    </message>
    <message>
        <source>| |B| - F | (total field error, nT)</source>
        <translation>| |B| - F |（总场误差，nT）</translation>
    </message>
    <message>
        <source>Stage details (solver&apos;s own text):</source>
        <translation>各阶段详情（求解器原文）：</translation>
    </message>
    <message numerus="yes">
        <source>%Ln sample(s)</source>
        <translation>
            <numerusform>%Ln 个样本</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SerialControls</name>
    <message>
        <source>port or path, e.g. /dev/pts/3</source>
        <translation>端口或路径，例如 /dev/pts/3</translation>
    </message>
    <message>
        <source>Pick a port (the list follows plug and unplug) or type a device path.</source>
        <translation>选择端口（列表随插拔更新）或输入设备路径。</translation>
    </message>
    <message>
        <source>no parity</source>
        <translation>无校验</translation>
    </message>
    <message>
        <source>even</source>
        <translation>偶校验</translation>
    </message>
    <message>
        <source>odd</source>
        <translation>奇校验</translation>
    </message>
    <message>
        <source>no flow control</source>
        <translation>无流控</translation>
    </message>
    <message>
        <source>RTS/CTS</source>
        <translation>RTS/CTS</translation>
    </message>
    <message>
        <source>XON/XOFF</source>
        <translation>XON/XOFF</translation>
    </message>
    <message>
        <source>$TCS: NMEA-style lines with checksum; CSV: the log&apos;s columns.</source>
        <translation>$TCS：带校验和的 NMEA 风格行；CSV：日志的列。</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>端口：</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SerialSource</name>
    <message>
        <source>Serial %1, %2 baud, %3</source>
        <translation>串口 %1，%2 波特，%3</translation>
    </message>
    <message>
        <source>No serial port chosen: pick one from the list or type a path.</source>
        <translation>未选择串口：请从列表中选择或输入路径。</translation>
    </message>
    <message numerus="yes">
        <source>%1 The port was closed; %n sample(s) acquired kept.</source>
        <translation>
            <numerusform>%1 端口已关闭；已采集的 %n 个样本均保留。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::PreparePanel</name>
    <message>
        <source>operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>运动</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>离群点</translation>
    </message>
    <message>
        <source>Drag on the plot to</source>
        <translation>在图上拖动以</translation>
    </message>
    <message>
        <source>exclude a time range</source>
        <translation>排除一段时间</translation>
    </message>
    <message>
        <source>set the time window</source>
        <translation>设定时间窗</translation>
    </message>
    <message>
        <source>Use all times</source>
        <translation>使用全部时间</translation>
    </message>
    <message>
        <source>Remove the time window: every time is used again.</source>
        <translation>取消时间窗：重新使用全部时间。</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>|B| raw (nT)</source>
        <translation>|B| 原始值 (nT)</translation>
    </message>
    <message>
        <source>|B|</source>
        <translation>|B|</translation>
    </message>
    <message>
        <source>outliers</source>
        <translation>离群点</translation>
    </message>
    <message>
        <source>Exclude moving segments</source>
        <translation>排除运动段</translation>
    </message>
    <message>
        <source>Leave out the samples taken while the array was turning (found with a stillness threshold from the noise), refreshed before each calibration.</source>
        <translation>去掉阵列转动时采集的样本（用由噪声求得的静止阈值识别），每次标定前重新检测。</translation>
    </message>
    <message>
        <source>Skip unreadable rows when opening a log</source>
        <translation>打开日志时跳过无法读取的行</translation>
    </message>
    <message>
        <source>A malformed row is skipped and counted (its file and line are named) instead of refusing the log.</source>
        <translation>格式错误的行被跳过并计数（给出文件和行号），而不是拒绝整个日志。</translation>
    </message>
    <message>
        <source>Exclude outliers</source>
        <translation>排除离群点</translation>
    </message>
    <message>
        <source>Exclude the samples the last robust fit flagged, then calibrate again.</source>
        <translation>排除上次稳健拟合标出的样本，然后重新标定。</translation>
    </message>
    <message>
        <source>Re-include outliers</source>
        <translation>恢复离群点</translation>
    </message>
    <message>
        <source>From (s)</source>
        <translation>起 (s)</translation>
    </message>
    <message>
        <source>To (s)</source>
        <translation>止 (s)</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>原因</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>删除所选</translation>
    </message>
    <message>
        <source>Remove all</source>
        <translation>全部删除</translation>
    </message>
    <message>
        <source>Time window %1 s to %2 s</source>
        <translation>时间窗 %1 s 至 %2 s</translation>
    </message>
    <message>
        <source>All times</source>
        <translation>全部时间</translation>
    </message>
    <message>
        <source>No outliers flagged (a robust fit marks them here).</source>
        <translation>没有标出离群点（稳健拟合会在此标出）。</translation>
    </message>
    <message>
        <source>C_T raw (nT/m)</source>
        <translation>C_T 原始值 (nT/m)</translation>
    </message>
    <message>
        <source>C_T</source>
        <translation>C_T</translation>
    </message>
    <message numerus="yes">
        <source>%n outlier(s) flagged by the last fit (red crosses); outliers excluded: %1.</source>
        <translation>
            <numerusform>上次拟合标记了 %n 个离群点（红色叉号）；已作为离群点排除：%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The calibration uses %1 of %n sample(s).</source>
        <translation>
            <numerusform>校正使用 %n 个样本中的 %1 个。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SegmentMarks</name>
    <message>
        <source>Mark the samples from now on as background (no target near the array); press again to stop. Positioning subtracts the background.</source>
        <translation>把从现在起的样本标为背景（阵列附近没有目标）；再按一次停止。定位会减去背景。</translation>
    </message>
    <message>
        <source>Mark the samples from now on as target (the magnet near the array); press again to stop. Positioning locates it.</source>
        <translation>把从现在起的样本标为目标（磁体在阵列附近）；再按一次停止。定位会确定其位置。</translation>
    </message>
    <message>
        <source>Stop background</source>
        <translation>停止背景</translation>
    </message>
    <message>
        <source>Mark background</source>
        <translation>标记背景</translation>
    </message>
    <message>
        <source>Stop target</source>
        <translation>停止目标</translation>
    </message>
    <message>
        <source>Mark target</source>
        <translation>标记目标</translation>
    </message>
    <message>
        <source>Marking: background</source>
        <translation>正在标记：背景</translation>
    </message>
    <message>
        <source>Marking: target</source>
        <translation>正在标记：目标</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::FieldSettingsBox</name>
    <message>
        <source>Total field F (scalar and full models)</source>
        <translation>总场 F（标量与完整模型）</translation>
    </message>
    <message>
        <source>From the data (f_ref, else the ellipsoid)</source>
        <translation>来自数据（f_ref，否则取椭球）</translation>
    </message>
    <message>
        <source>Given</source>
        <translation>给定</translation>
    </message>
    <message>
        <source>IGRF-14 (place, date)</source>
        <translation>指定地点和日期的 IGRF-14</translation>
    </message>
    <message>
        <source>The total field |P B + Q| = F the scalar fit aims at.
From the data: the log&apos;s f_ref column, else the fitted ellipsoid&apos;s mean radius (no absolute scale).
IGRF-14: the main field at the place and date (WGS84); steel and crustal fields indoors can differ from it by hundreds of nT.</source>
        <translation>标量拟合的目标总场 |P B + Q| = F。
来自数据：日志的 f_ref 列，否则取拟合椭球的平均半径（无绝对标度）。
IGRF-14：该地点和日期的主磁场（WGS84）；室内钢材与地壳磁场可与之相差数百 nT。</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>F (nT)</source>
        <translation>F（nT）</translation>
    </message>
    <message>
        <source>Latitude (°N)</source>
        <translation>纬度（°N）</translation>
    </message>
    <message>
        <source>Longitude (°E)</source>
        <translation>经度（°E）</translation>
    </message>
    <message>
        <source>Height (m, WGS84)</source>
        <translation>高度（m，WGS84）</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>日期（UTC）</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SiteSettingsBox</name>
    <message>
        <source>Site</source>
        <translation>场地</translation>
    </message>
    <message>
        <source>Site gradient: estimate</source>
        <translation>场地梯度：估计</translation>
    </message>
    <message>
        <source>Estimates the gradient of the rotation site itself (constant in the lab frame) with the sensors, so that it no longer biases the offsets of sensors 3 and 4.
Needs the array&apos;s attitude for every sample: qw,qx,qy,qz columns from a turntable encoder or an IMU, or the guided plan&apos;s nominal attitudes.
C_T after is then of the measured tensor minus the modelled site gradient.</source>
        <translation>与传感器一起估计旋转场地自身的梯度（在实验室坐标系中为常量），使其不再使传感器 3 和 4 的零偏产生偏差。
需要每个样本的阵列姿态：来自转台编码器或 IMU 的 qw,qx,qy,qz 列，或引导计划的名义姿态。
此时校正后的 C_T 为测量张量减去模型化场地梯度后的值。</translation>
    </message>
    <message>
        <source>Automatic (the log&apos;s qw,qx,qy,qz columns)</source>
        <translation>自动（日志的 qw,qx,qy,qz 列）</translation>
    </message>
    <message>
        <source>The log&apos;s qw,qx,qy,qz columns</source>
        <translation>日志的 qw,qx,qy,qz 列</translation>
    </message>
    <message>
        <source>The guided turntable plan (each row&apos;s step)</source>
        <translation>引导转台计划（每行的 step）</translation>
    </message>
    <message>
        <source>Where the attitude of each sample comes from (site gradient only). The guided plan&apos;s nominal attitudes need a log with the step column.</source>
        <translation>每个样本的姿态来源（仅用于场地梯度）。引导计划的名义姿态需要带 step 列的日志。</translation>
    </message>
    <message>
        <source>Attitudes</source>
        <translation>姿态</translation>
    </message>
    <message>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Offset drift (nT/°C)</source>
        <translation>零偏漂移（nT/°C）</translation>
    </message>
    <message>
        <source>Offset and scale drift</source>
        <translation>零偏和标度漂移</translation>
    </message>
    <message>
        <source>Linear temperature terms of sensors 3 and 4 about the log&apos;s mean temperature T_ref: Q(T) = Q + K (T - T_ref).
Needs a temp_C (or temp1_C..temp4_C) column and a span of at least 2 °C (a warm-up, or a second rotation at another temperature).</source>
        <translation>传感器 3 和 4 关于日志平均温度 T_ref 的线性温度项：Q(T) = Q + K (T - T_ref)。
需要 temp_C（或 temp1_C..temp4_C）列，且温度跨度至少 2 °C（预热过程，或在另一温度下再做一次旋转）。</translation>
    </message>
    <message>
        <source>Temperature term</source>
        <translation>温度项</translation>
    </message>
</context>
<context>
    <name>SiteRows</name>
    <message>
        <source>n/d</source>
        <translation>未确定</translation>
    </message>
    <message>
        <source>dQ/dT (nT/°C)</source>
        <translation>dQ/dT（nT/°C）</translation>
    </message>
    <message>
        <source>not identifiable</source>
        <translation>不可辨识</translation>
    </message>
    <message>
        <source>dP/dT row %1 (1/°C)</source>
        <translation>dP/dT 第 %1 行（1/°C）</translation>
    </message>
    <message>
        <source>Site gradient (lab frame): C_T %1 nT/m, the site&apos;s own; residual C_T after correction: %2 nT/m RMS.</source>
        <translation>场地梯度（实验室坐标系）：场地自身的 C_T 为 %1 nT/m；校正后残余 C_T：%2 nT/m RMS。</translation>
    </message>
    <message>
        <source>C_T after is of the measured tensor minus the modelled site gradient.</source>
        <translation>校正后的 C_T 为测量张量减去模型化场地梯度后的值。</translation>
    </message>
    <message>
        <source>offset and scale</source>
        <translation>零偏和标度</translation>
    </message>
    <message>
        <source>offset</source>
        <translation>零偏</translation>
    </message>
    <message>
        <source>Temperature terms (%1) about T_ref = %2 °C, the log&apos;s mean; the samples span %3 °C.</source>
        <translation>温度项（%1）以 T_ref = %2 °C（日志平均温度）为参考；样本温度跨度 %3 °C。</translation>
    </message>
    <message>
        <source>Temperature terms (%1) not identifiable: the samples span only %2 °C.</source>
        <translation>温度项（%1）不可辨识：样本温度跨度仅 %2 °C。</translation>
    </message>
    <message>
        <source>G_lab row x (nT/m)</source>
        <translation>G_lab x 行（nT/m）</translation>
    </message>
    <message>
        <source>G_lab row y (nT/m)</source>
        <translation>G_lab y 行（nT/m）</translation>
    </message>
    <message>
        <source>G_lab row z (nT/m)</source>
        <translation>G_lab z 行（nT/m）</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::TemperaturePlot</name>
    <message>
        <source>C_T against temperature, before and after correction</source>
        <translation>校正前后 C_T 随温度的变化</translation>
    </message>
    <message>
        <source>temperature (°C)</source>
        <translation>温度（°C）</translation>
    </message>
    <message>
        <source>before</source>
        <translation>校正前</translation>
    </message>
    <message>
        <source>after</source>
        <translation>校正后</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::GuardedApplication</name>
    <message>
        <source>An internal error stopped the last action: %1.</source>
        <translation>内部错误中止了上一个操作：%1。</translation>
    </message>
    <message>
        <source>No acquisition was running. Please report this error.</source>
        <translation>当时没有正在进行的采集。请报告此错误。</translation>
    </message>
    <message>
        <source>The samples acquired so far are safe in the session journal %1. Save the session (File &gt; Save session log), then restart TensorCal; please report this error.</source>
        <translation>已采集的样本安全保存在会话日志 %1 中。请保存会话（文件 &gt; 保存会话记录），然后重新启动 TensorCal；并请报告此错误。</translation>
    </message>
    <message>
        <source>an unknown exception</source>
        <translation>未知异常</translation>
    </message>
    <message>
        <source>TensorCal: internal error</source>
        <translation>TensorCal：内部错误</translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SessionActions</name>
    <message>
        <source>Who, where and with what: written into the session log</source>
        <translation>谁、在哪里、用什么仪器：写入会话记录</translation>
    </message>
    <message>
        <source>Session &amp;details...</source>
        <translation>会话详情(&amp;D)...</translation>
    </message>
    <message>
        <source>&amp;Save session log</source>
        <translation>保存会话记录(&amp;S)</translation>
    </message>
    <message>
        <source>Save session log &amp;as...</source>
        <translation>会话记录另存为(&amp;A)...</translation>
    </message>
    <message>
        <source>Session details: not entered</source>
        <translation>会话详情：未填写</translation>
    </message>
    <message>
        <source>Session: %1</source>
        <translation>会话：%1</translation>
    </message>
    <message>
        <source>Save session log</source>
        <translation>保存会话记录</translation>
    </message>
    <message>
        <source>The session has no samples yet.</source>
        <translation>会话中还没有样本。</translation>
    </message>
    <message>
        <source>tensorcal logs (*.csv)</source>
        <translation>tensorcal 日志 (*.csv)</translation>
    </message>
    <message>
        <source>Could not save the session log %1: %2</source>
        <translation>无法保存会话记录 %1：%2</translation>
    </message>
    <message>
        <source>Unsaved samples</source>
        <translation>未保存的样本</translation>
    </message>
    <message>
        <source>Save them before %1?</source>
        <translation>在%1之前保存它们吗？</translation>
    </message>
    <message numerus="yes">
        <source>Saved %Ln sample(s) to %1.</source>
        <translation>
            <numerusform>已将 %Ln 个样本保存到 %1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The session has %Ln sample(s) not saved in a log.</source>
        <translation>
            <numerusform>会话中有 %Ln 个样本尚未保存到日志。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>tensorcal::ui::SessionDialog</name>
    <message>
        <source>Session details</source>
        <translation>会话详情</translation>
    </message>
    <message>
        <source>e.g. magnetically quiet hut, field station</source>
        <translation>例如：磁静小屋、野外观测站</translation>
    </message>
    <message>
        <source>e.g. S1 1042, S2 1043, S3 1044, S4 1045</source>
        <translation>例如：S1 1042, S2 1043, S3 1044, S4 1045</translation>
    </message>
    <message>
        <source>&amp;Operator:</source>
        <translation>操作员(&amp;O)：</translation>
    </message>
    <message>
        <source>&amp;Site:</source>
        <translation>地点(&amp;S)：</translation>
    </message>
    <message>
        <source>&amp;Instrument:</source>
        <translation>仪器(&amp;I)：</translation>
    </message>
    <message>
        <source>&amp;Array serials:</source>
        <translation>阵列序列号(&amp;A)：</translation>
    </message>
    <message>
        <source>&amp;Notes:</source>
        <translation>备注(&amp;N)：</translation>
    </message>
    <message>
        <source>Written into the session log, the calibration file and the report. Remembered for each instrument.</source>
        <translation>写入会话记录、校正文件和报告。按仪器分别记住。</translation>
    </message>
</context>
<context>
    <name>FieldText</name>
    <message>
        <source>given (--field or the settings)</source>
        <translation>给定（--field 或设置）</translation>
    </message>
    <message>
        <source>the log&apos;s f_ref column (mean over the samples)</source>
        <translation>日志的 f_ref 列（各样本的均值）</translation>
    </message>
    <message>
        <source>the fitted ellipsoid&apos;s geometric-mean radius (no field given: the absolute scale is not determined)</source>
        <translation>拟合椭球的几何平均半径（未给定总场：绝对标度不确定）</translation>
    </message>
    <message>
        <source>Total field F = %1 nT, source: %2</source>
        <translation>总场 F = %1 nT，来源：%2</translation>
    </message>
    <message>
        <source>IGRF-14 at the place and date given (--igrf)</source>
        <translation>给定地点和日期的 IGRF-14（--igrf）</translation>
    </message>
    <message>
        <source>Total field F = %1 nT, source: IGRF-14 at %2 deg, %3 deg, %4 m above the WGS84 ellipsoid on %5 (the main field only)</source>
        <translation>总场 F = %1 nT，来源：IGRF-14，位置 %2 度、%3 度，WGS84 椭球面以上 %4 m，日期 %5（仅主磁场）</translation>
    </message>
</context>
</TS>
