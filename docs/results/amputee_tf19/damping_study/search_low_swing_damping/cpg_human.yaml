# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/damping_study/search_low_swing_damping/report.json); the constants it searched over are marked in their notes.
# The damping study's third start (docs/amputees.md section 3): cpg_start.yaml with the knee's
# damping moved into its stiffness-proportional part: damping_knee 5 N m s/rad (critical damping of
# the shank and foot about the knee at the swing stiffness, 21.7 N m/rad) and
# damping_per_stiffness_knee 0.04 s (about the 57.7 N m s/rad of cpg_start.yaml at the stance
# stiffness, about 1240 N m/rad).
# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/search_stage6/report.json); the constants it searched over are marked in their notes.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/search_stage5/report.json); the constants it searched over are marked in their notes.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/search_stage4/report.json); the constants it searched over are marked in their notes.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/search_stage3/report.json); the constants it searched over are marked in their notes.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/search_stage2/report.json); the constants it searched over are marked in their notes.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/amputee_tf19/search/report.json); the constants it searched over are marked in their notes.
# The human-like gait's CPG (params/cpg_human.yaml) with every time constant scaled by TF19's
# estimated stride time over the human gait's (1.4550 / 1.1955 s): the start of TF19's search.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/human_gait/search_stage2/report.json); the constants it searched over are marked in their notes.
# The CPG found by the human-like gait search (apps/search_gait, docs/results/human_gait/search/report.json); the constants it searched over are marked in their notes.
# The CPG for the COUPLED WALKING MODEL (runtime/walker/coupled_gait.hpp, apps/walk.cpp): params/cpg.yaml
# with the values of 22 entries changed (and the claims re-measured) so that the coupled model
# walks; docs/cpg.md section 10 "Tuning for the coupled model" lists every change and why.
# Same keys, same equations; the changed entries say "coupled-model tuning" and give the cpg.yaml
# value. params/cpg.yaml stays the network fitted to the measured gait (its claims and the design
# targets tests/test_matsuoka_cpg.cpp encodes: knee reference never below -2 deg, ankle amplitude
# 15 +- 3 deg); these tuned values leave those targets (knee reference -12.4 deg, ankle 9.7 deg),
# which is why they live in their own file. Keep the two in step when cpg.yaml's structure changes.
# Central pattern generator of the healthy-limb drive: seed paper Eqs. (12)-(14), MODEL.md
# "Healthy-limb drive: CPG". Equations, symbols and the reasoning behind every value: docs/cpg.md.
# Read by gait::MatsuokaCpg (runtime/control/matsuoka_cpg.hpp). Joints: hip1 = healthy hip (a1),
# hip2 = stump hip (a2), knee and ankle of the healthy leg; angles as in MODEL.md (flexion and
# dorsiflexion positive). The paper takes its CPG constants from Huang & Wang (2016) without
# listing them, so every value below is chosen here; none is copied from that paper.
#
# Each joint of each network is a Matsuoka half-centre pair (neurons e, f):
#   tau_j u' = -u - beta v - a y_other + c_j u0 +/- (sum_i w_ji x_i + wv_ji xv_i + D_j x_j) + F
#   tau'_j v' = -v + y,  y = max(0, u),  x = y_e - y_f,  xv = v_e - v_f,  tau'_j = ratio * tau_j

# ---- trajectory network (Eq. 14) ----------------------------------------------------------
beta: {value: 2.5, unit: "1", note: "adaptation gain (paper beta); 2.5 is the value commonly used with Matsuoka oscillators (e.g. Taga et al. 1991, Williamson 1998)"}
mutual_inhibition: {value: 2.2, unit: "1", note: "e<->f inhibition a (w_fe); must lie in (1 + 1/ratio, 1 + beta) = (2, 3.5) for the pair to oscillate (Matsuoka 1985/1987); 2.2 sits near the lower edge, where the output is nearly sinusoidal (isolated pair: 99 % of its power in the fundamental, 97 % at the hips' effective a = 2.6) and the describing-function period formula is accurate, yet leaves room for the hip cross-inhibition, which raises the effective a to 2.6"}
tonic_input: {value: 1.0, unit: "1", note: "tonic drive u^e (paper); the network is positively homogeneous, so u^e only scales the neural amplitude (absorbed by amplitude_*); 1 is the usual normalisation"}
adaptation_ratio: {value: 1.0, unit: "1", note: "tau'/tau; Eq. (14) uses the same tau_i for u and v, i.e. ratio 1 (the paper's form, kept)"}
tau_hip1: {value: 0.222121, unit: s, note: "time constant tau_i; the period is 6.55 tau: 1.455 s, TF19's estimated stride time (records/TF19.subject.yaml)"}
tau_hip2: {value: 0.222121, unit: s, note: "= tau_hip1: the two hips are mirror images, locked in antiphase"}
tau_knee: {value: 0.222121, unit: s, note: "= tau_hip1: every pair has the same natural period; the phase lags come from the couplings, not from detuning (detuning locks only near the edge of the locking range, docs/cpg.md)"}
tau_ankle: {value: 0.222121, unit: s, note: "= tau_hip1, as tau_knee"}
c_hip1: {value: 1.0, unit: "1", note: "paper c_i (scales the tonic input of joint i); all 1, amplitudes are set by amplitude_*"}
c_hip2: {value: 1.0, unit: "1", note: "paper c_i, as c_hip1"}
c_knee: {value: 1.0, unit: "1", note: "paper c_i, as c_hip1"}
c_ankle: {value: 1.0, unit: "1", note: "paper c_i, as c_hip1"}
drive_point_hip1: {value: 0.0, unit: "1", note: "D_i = sum_j w_ij d_ij, the paper's driving-point term (only this sum enters); 0: not needed, the self-coupling it gives only shifts the effective a"}
drive_point_hip2: {value: 0.0, unit: "1", note: "D_i, as drive_point_hip1"}
drive_point_knee: {value: 0.0, unit: "1", note: "D_i, as drive_point_hip1"}
drive_point_ankle: {value: 0.0, unit: "1", note: "D_i, as drive_point_hip1"}
# Inter-joint coupling w_<i>_<j> (paper w_ij): output x_j of pair j into pair i (+ on e, - on f).
# wv_<i>_<j>: the same for the adaptation difference xv_j, which lags x_j by about 45 deg and so
# gives the quadrature component needed to set arbitrary lags (an addition to Eq. 14, docs/cpg.md).
# Topology: hip1 <-> hip2 (mutual inhibition, antiphase), hip1 -> knee -> ankle (one-way).
w_hip1_hip2: {value: -0.2, unit: "1", note: "mutual inhibition between the hips: antiphase (pi) is the stable pattern; |w| kept small because it raises the effective a by 2|w| (a + 0.4 = 2.6 < 3.5)"}
w_hip2_hip1: {value: -0.2, unit: "1", note: "symmetric with w_hip1_hip2, so the lag is exactly pi"}
w_hip1_knee: {value: 0.0, unit: "1", note: "no feedback from the leg joints into the hip rhythm: the hips set the period alone"}
w_hip1_ankle: {value: 0.0, unit: "1", note: "as w_hip1_knee"}
w_hip2_knee: {value: 0.0, unit: "1", note: "unused link"}
w_hip2_ankle: {value: 0.0, unit: "1", note: "unused link"}
w_knee_hip1: {value: 0.69714762247241291, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.263745). human-like gait search (cpg_human.yaml: 0.333422). human-like gait search (cpg_human.yaml: 0.324227). human-like gait search (cpg_human.yaml: 0.327512). human-like gait search (cpg_human.yaml: 0.342553). human-like gait search (cpg_human.yaml: 0.235268). human-like gait search (cpg_tf19_start.yaml: 0.220183). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.3570833701138203). human-like gait search (cpg_walk.yaml: 0.39400000000000002). coupled-model tuning (cpg.yaml: 0.252): hip1 -> knee drive rotated from angle 5.033 to 5.228 rad (magnitude 0.8): the knee flexes about 0.08 of a cycle later relative to the hip, so the swing knee is still flexed while the thigh comes forward (toe clearance)"}
w_knee_hip2: {value: 0.0, unit: "1", note: "unused link (hip2 is -hip1; driving from hip1 alone suffices)"}
w_knee_ankle: {value: 0.0, unit: "1", note: "unused link (one-way chain)"}
w_ankle_hip1: {value: 0.0, unit: "1", note: "unused link: the ankle is driven through the knee, whose lag relative to the ankle (-2.37 rad) lies where the lag depends weakly on the weights; a direct hip1 -> ankle link would need the steep part (docs/cpg.md)"}
w_ankle_hip2: {value: 0.0, unit: "1", note: "unused link"}
w_ankle_knee: {value: -0.57157136072961134, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: -0.137983). human-like gait search (cpg_human.yaml: -0.150986). human-like gait search (cpg_human.yaml: -0.019252). human-like gait search (cpg_human.yaml: -0.136194). human-like gait search (cpg_human.yaml: -0.135683). human-like gait search (cpg_human.yaml: -0.57389). human-like gait search (cpg_tf19_start.yaml: -0.332634). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: -0.34653767288234311). human-like gait search (cpg_walk.yaml: -0.47799999999999998). knee -> ankle; with wv_ankle_knee a drive of magnitude 0.8 at angle 4.073 rad, tuned for an ankle lag of 2.284 rad behind hip1"}
wv_hip1_hip2: {value: 0.0, unit: "1", note: "unused"}
wv_hip2_hip1: {value: 0.0, unit: "1", note: "unused"}
wv_hip1_knee: {value: 0.0, unit: "1", note: "unused"}
wv_hip1_ankle: {value: 0.0, unit: "1", note: "unused"}
wv_hip2_knee: {value: 0.0, unit: "1", note: "unused"}
wv_hip2_ankle: {value: 0.0, unit: "1", note: "unused"}
wv_knee_hip1: {value: -0.53607147455241733, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: -0.548455). human-like gait search (cpg_human.yaml: -0.729114). human-like gait search (cpg_human.yaml: -0.735181). human-like gait search (cpg_human.yaml: -0.741447). human-like gait search (cpg_human.yaml: -0.70117). human-like gait search (cpg_human.yaml: -0.355648). human-like gait search (cpg_tf19_start.yaml: -0.8). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: -0.54936073520737394). human-like gait search (cpg_walk.yaml: -0.69599999999999995). coupled-model tuning (cpg.yaml: -0.759): quadrature part of the rotated hip1 -> knee drive (see w_knee_hip1)"}
wv_knee_hip2: {value: 0.0, unit: "1", note: "unused"}
wv_knee_ankle: {value: 0.0, unit: "1", note: "unused"}
wv_ankle_hip1: {value: 0.0, unit: "1", note: "unused"}
wv_ankle_hip2: {value: 0.0, unit: "1", note: "unused"}
wv_ankle_knee: {value: 0.26768414751801006, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: -0.439885). human-like gait search (cpg_human.yaml: -0.432036). human-like gait search (cpg_human.yaml: -0.538099). human-like gait search (cpg_human.yaml: -0.586995). human-like gait search (cpg_human.yaml: -0.8). human-like gait search (cpg_human.yaml: -0.691819). human-like gait search (cpg_tf19_start.yaml: -0.589419). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: -0.62685763900878821). human-like gait search (cpg_walk.yaml: -0.64200000000000002). quadrature part of the knee -> ankle drive (see w_ankle_knee)"}
# Output theta_ref_j = clamp(offset_j + amplitude_j * x_j, -pi/2, pi/2). Targets: the measured
# range of each joint over the two strides of data/gait_primary.csv (ankle: +-15 deg, see note).
offset_hip1: {value: 0.12698223386035273, unit: rad, note: "human-like gait search (cpg_human.yaml: 0.125966). human-like gait search (cpg_human.yaml: 0.190254). human-like gait search (cpg_human.yaml: 0.150353). human-like gait search (cpg_human.yaml: 0.163675). human-like gait search (cpg_human.yaml: 0.150973). human-like gait search (cpg_tf19_start.yaml: 0.249011). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.23558592510134452). human-like gait search (cpg_walk.yaml: 0.24099999999999999). coupled-model tuning (cpg.yaml: 0.127): healthy thigh reference centred 0.114 rad further forward: the healthy leg lands well ahead and the body vaults over it"}
offset_hip2: {value: 0.18055220604649413, unit: rad, note: "human-like gait search (cpg_human.yaml: 0.180438). human-like gait search (cpg_human.yaml: 0.116109). human-like gait search (cpg_human.yaml: 0.12661). human-like gait search (cpg_human.yaml: 0.11705). human-like gait search (cpg_human.yaml: 0.125312). human-like gait search (cpg_tf19_start.yaml: 0.127106). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.17719296626530895). human-like gait search (cpg_walk.yaml: 0.183). coupled-model tuning (cpg.yaml: 0.127): stump reference centred 0.056 rad further forward"}
offset_knee: {value: 0.33280080737660234, unit: rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.275007). human-like gait search (cpg_human.yaml: 0.285615). human-like gait search (cpg_human.yaml: 0.343532). human-like gait search (cpg_human.yaml: 0.412118). human-like gait search (cpg_human.yaml: 0.339603). human-like gait search (cpg_human.yaml: 0.47163). human-like gait search (cpg_tf19_start.yaml: 0.549164). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.39381599599609141). human-like gait search (cpg_walk.yaml: 0.38200000000000001). coupled-model tuning (cpg.yaml: 0.614): healthy knee reference range -0.22 to 0.98 rad: it reaches 12.4 deg of hyperextension in stance (there is no anatomical stop in the model), which locks the stance knee"}
offset_ankle: {value: 0.32793144821055936, unit: rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.176408). human-like gait search (cpg_human.yaml: 0.217237). human-like gait search (cpg_human.yaml: 0.266643). human-like gait search (cpg_human.yaml: 0.2608). human-like gait search (cpg_human.yaml: 0.279789). human-like gait search (cpg_human.yaml: 0.18738). human-like gait search (cpg_tf19_start.yaml: 0.170103). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.086305939611410809). human-like gait search (cpg_walk.yaml: 0.125). coupled-model tuning (cpg.yaml: 0.025): ankle reference centred 7 deg dorsiflexed: toe clearance of the rod foot (the model's ankle is at sole height)"}
amplitude_hip1: {value: 1.2407689490067999, unit: rad, note: "human-like gait search (cpg_human.yaml: 1.21491). human-like gait search (cpg_human.yaml: 1.10353). human-like gait search (cpg_human.yaml: 1.18829). human-like gait search (cpg_human.yaml: 1.05193). human-like gait search (cpg_human.yaml: 0.895895). human-like gait search (cpg_tf19_start.yaml: 0.70766). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.69280455533381746). human-like gait search (cpg_walk.yaml: 0.71199999999999997). coupled-model tuning (cpg.yaml: 0.651): healthy thigh reference +-0.31 rad"}
amplitude_hip2: {value: 1.0234103671653099, unit: rad, note: "human-like gait search (cpg_human.yaml: 1.05843). human-like gait search (cpg_human.yaml: 1.14343). human-like gait search (cpg_human.yaml: 1.132). human-like gait search (cpg_human.yaml: 1.16559). human-like gait search (cpg_human.yaml: 1.04723). human-like gait search (cpg_tf19_start.yaml: 0.722854). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.84521440208974563). human-like gait search (cpg_walk.yaml: 1.028). coupled-model tuning (cpg.yaml: 0.651): stump reference +-0.45 rad: a large prosthetic-side swing, so the passive shank is thrown forward and reaches the knee stop before heel strike"}
amplitude_knee: {value: 0.56512418950487953, unit: rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.873732). human-like gait search (cpg_human.yaml: 0.796132). human-like gait search (cpg_human.yaml: 0.741464). human-like gait search (cpg_human.yaml: 0.865001). human-like gait search (cpg_human.yaml: 0.887468). human-like gait search (cpg_human.yaml: 0.638733). human-like gait search (cpg_tf19_start.yaml: 0.989886). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.82655271306490397). human-like gait search (cpg_walk.yaml: 1.282). coupled-model tuning (cpg.yaml: 1.061): see offset_knee"}
amplitude_ankle: {value: 0.23530682142169762, unit: rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.493034). human-like gait search (cpg_human.yaml: 0.484133). human-like gait search (cpg_human.yaml: 0.484064). human-like gait search (cpg_human.yaml: 0.435039). human-like gait search (cpg_human.yaml: 0.375854). human-like gait search (cpg_human.yaml: 0.317665). human-like gait search (cpg_tf19_start.yaml: 0.174035). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.23145749479441768). human-like gait search (cpg_walk.yaml: 0.28000000000000003). coupled-model tuning (cpg.yaml: 0.428): ankle reference +-9.7 deg"}
# ---- stiffness network (Eq. 13) -----------------------------------------------------------
beta_s: {value: 2.5, unit: "1", note: "as beta"}
mutual_inhibition_s: {value: 2.2, unit: "1", note: "as mutual_inhibition"}
tonic_input_s: {value: 1.0, unit: "1", note: "u^s (paper); scale absorbed by k_gain_*"}
adaptation_ratio_s: {value: 1.0, unit: "1", note: "Eq. (13) uses tau_i^s for u and v: ratio 1"}
tau_s_hip1: {value: 0.222121, unit: s, note: "= tau_hip1: natural period equal to the rhythm it is locked to"}
tau_s_hip2: {value: 0.222121, unit: s, note: "= tau_hip1"}
tau_s_knee: {value: 0.222121, unit: s, note: "= tau_hip1"}
tau_s_ankle: {value: 0.222121, unit: s, note: "= tau_hip1"}
c_s_hip1: {value: 1.0, unit: "1", note: "paper c_i^s; all 1"}
c_s_hip2: {value: 1.0, unit: "1", note: "paper c_i^s"}
c_s_knee: {value: 1.0, unit: "1", note: "paper c_i^s"}
c_s_ankle: {value: 1.0, unit: "1", note: "paper c_i^s"}
drive_point_s_hip1: {value: 0.0, unit: "1", note: "D_i^s (paper d_ij^s summed); 0, as drive_point_hip1"}
drive_point_s_hip2: {value: 0.0, unit: "1", note: "D_i^s"}
drive_point_s_knee: {value: 0.0, unit: "1", note: "D_i^s"}
drive_point_s_ankle: {value: 0.0, unit: "1", note: "D_i^s"}
w_s_hip1_hip2: {value: 0.0, unit: "1", note: "paper w_ij^s; 0: each stiffness pair is locked to its own joint's trajectory pair instead (w_s_from_trajectory), which fixes its phase; links among the stiffness pairs would only add redundant loops"}
w_s_hip1_knee: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_hip1_ankle: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_hip2_hip1: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_hip2_knee: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_hip2_ankle: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_knee_hip1: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_knee_hip2: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_knee_ankle: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_ankle_hip1: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_ankle_hip2: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
w_s_ankle_knee: {value: 0.0, unit: "1", note: "paper w_ij^s, unused"}
# Trajectory -> stiffness lock (not in Eq. 13: without it the two networks' relative phase is
# neutral, a torus rather than a limit cycle). Drive magnitude 0.8; angles tuned numerically
# for the stiffness onsets claimed below.
w_s_from_trajectory_hip1: {value: -0.405, unit: "1", note: "x_hip1 into stiffness pair hip1 (angle 2.1015 rad with wv)"}
wv_s_from_trajectory_hip1: {value: 0.690, unit: "1", note: "xv_hip1 into stiffness pair hip1"}
w_s_from_trajectory_hip2: {value: -0.405, unit: "1", note: "= hip1 (mirror image)"}
wv_s_from_trajectory_hip2: {value: 0.690, unit: "1", note: "= hip1"}
w_s_from_trajectory_knee: {value: -0.80218058964592565, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.209164). human-like gait search (cpg_human.yaml: 0.0462867). human-like gait search (cpg_human.yaml: 0.245434). human-like gait search (cpg_human.yaml: 0.102445). human-like gait search (cpg_human.yaml: 0.341317). human-like gait search (cpg_human.yaml: 0.384293). human-like gait search (cpg_tf19_start.yaml: -0.590127). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: -0.84141306940729976). human-like gait search (cpg_walk.yaml: -0.746). x_knee into stiffness pair knee (angle 2.772 rad)"}
wv_s_from_trajectory_knee: {value: 0.97962286926149122, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.961762). human-like gait search (cpg_human.yaml: 0.854092). human-like gait search (cpg_human.yaml: 0.724549). human-like gait search (cpg_human.yaml: 0.521486). human-like gait search (cpg_human.yaml: 0.309476). human-like gait search (cpg_human.yaml: 0.466312). human-like gait search (cpg_tf19_start.yaml: 0.882101). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.6623943964627379). human-like gait search (cpg_walk.yaml: 0.28899999999999998). xv_knee into stiffness pair knee"}
w_s_from_trajectory_ankle: {value: 0.17402691442827245, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.590335). human-like gait search (cpg_human.yaml: 0.504445). human-like gait search (cpg_human.yaml: 0.278232). human-like gait search (cpg_human.yaml: 0.42746). human-like gait search (cpg_human.yaml: 0.671796). human-like gait search (cpg_human.yaml: 0.294398). human-like gait search (cpg_tf19_start.yaml: 0.839178). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 1). human-like gait search (cpg_walk.yaml: 0.78200000000000003). x_ankle into stiffness pair ankle (angle -0.2104 rad)"}
wv_s_from_trajectory_ankle: {value: 0.030781258646205734, unit: "1", note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0.655118). human-like gait search (cpg_human.yaml: 0.702709). human-like gait search (cpg_human.yaml: 0.637243). human-like gait search (cpg_human.yaml: 0.571309). human-like gait search (cpg_human.yaml: 0.260797). human-like gait search (cpg_human.yaml: -0.431151). human-like gait search (cpg_tf19_start.yaml: 0.127359). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.017241304915359246). human-like gait search (cpg_walk.yaml: -0.16700000000000001). xv_ankle into stiffness pair ankle"}
# k_j = k_min_j + k_gain_j * max(0, u^s_e,j). Order of magnitude of human quasi-stiffness in
# level walking, 70 kg subject (docs/cpg.md): hip ~1-3, knee ~2-4, ankle ~4-6 N m/rad/kg.
k_min_hip1: {value: 958.75754439671732, unit: N*m/rad, note: "human-like gait search (cpg_human.yaml: 880.895). human-like gait search (cpg_human.yaml: 1061.23). human-like gait search (cpg_human.yaml: 939.812). human-like gait search (cpg_human.yaml: 1088.1). human-like gait search (cpg_human.yaml: 1251.42). human-like gait search (cpg_tf19_start.yaml: 1426.67). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 1317.209754525702). human-like gait search (cpg_walk.yaml: 1640). coupled-model tuning (cpg.yaml: 60.0): hip servo stiffness, constant (k_gain 0): with the trunk held vertical the hip torques act on the world, and a stiff hip makes each thigh follow its reference"}
k_min_hip2: {value: 697.05513389815906, unit: N*m/rad, note: "human-like gait search (cpg_human.yaml: 781.989). human-like gait search (cpg_human.yaml: 917.384). human-like gait search (cpg_human.yaml: 1049.39). human-like gait search (cpg_human.yaml: 1043.18). human-like gait search (cpg_human.yaml: 1742.87). human-like gait search (cpg_tf19_start.yaml: 1777.5). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 1929.9446861460099). human-like gait search (cpg_walk.yaml: 1640). coupled-model tuning (cpg.yaml: 60.0): = k_min_hip1"}
k_min_knee: {value: 50.187222193256773, unit: N*m/rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 21.676). human-like gait search (cpg_human.yaml: 26.3103). human-like gait search (cpg_human.yaml: 102.187). human-like gait search (cpg_human.yaml: 99.8875). human-like gait search (cpg_human.yaml: 101.775). human-like gait search (cpg_human.yaml: 72.5792). human-like gait search (cpg_tf19_start.yaml: 62.7752). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 215.78605756609997). human-like gait search (cpg_walk.yaml: 390). coupled-model tuning (cpg.yaml: 20.0): swing knee stiffness"}
k_min_ankle: {value: 227.97066434039158, unit: N*m/rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 35.5537). human-like gait search (cpg_human.yaml: 39.1423). human-like gait search (cpg_human.yaml: 54.9522). human-like gait search (cpg_human.yaml: 54.7701). human-like gait search (cpg_human.yaml: 68.9124). human-like gait search (cpg_human.yaml: 56.472). human-like gait search (cpg_tf19_start.yaml: 119.193). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 187.44353012754311). human-like gait search (cpg_walk.yaml: 200). coupled-model tuning (cpg.yaml: 30.0): swing ankle holds the foot near its reference (clearance)"}
k_gain_hip1: {value: 0.0, unit: N*m/rad, note: "coupled-model tuning (cpg.yaml: 300.0): no modulation of the hip stiffness"}
k_gain_hip2: {value: 0.0, unit: N*m/rad, note: "coupled-model tuning (cpg.yaml: 300.0): = k_gain_hip1"}
k_gain_knee: {value: 1285.149349022523, unit: N*m/rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 872.823). human-like gait search (cpg_human.yaml: 776.847). human-like gait search (cpg_human.yaml: 596.151). human-like gait search (cpg_human.yaml: 668.228). human-like gait search (cpg_human.yaml: 968.638). human-like gait search (cpg_human.yaml: 2674.1). human-like gait search (cpg_tf19_start.yaml: 2384.27). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 3061.2561280098075). human-like gait search (cpg_walk.yaml: 3890). coupled-model tuning (cpg.yaml: 398.0): stance knee peaks near 2600 N m/rad: the stance knee carries the body"}
k_gain_ankle: {value: 396.75205643042199, unit: N*m/rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 292.633). human-like gait search (cpg_human.yaml: 221.888). human-like gait search (cpg_human.yaml: 279.794). human-like gait search (cpg_human.yaml: 330.78). human-like gait search (cpg_human.yaml: 457.361). human-like gait search (cpg_human.yaml: 536.679). human-like gait search (cpg_tf19_start.yaml: 1002.87). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 1225.7927551562202). human-like gait search (cpg_walk.yaml: 1500). coupled-model tuning (cpg.yaml: 503.0): stance ankle peaks near 1150 N m/rad"}
# Eq. (12) damping c_j: about 0.2-0.5 of critical at k_min with the limb inertia about the joint.
damping_hip1: {value: 216.61245325932938, unit: N*m*s/rad, note: "human-like gait search (cpg_human.yaml: 180.679). human-like gait search (cpg_human.yaml: 186.782). human-like gait search (cpg_human.yaml: 180.035). human-like gait search (cpg_human.yaml: 170.392). human-like gait search (cpg_human.yaml: 161.442). human-like gait search (cpg_tf19_start.yaml: 135.473). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 136.31485405568003). human-like gait search (cpg_walk.yaml: 148). coupled-model tuning (cpg.yaml: 10.0): zeta ~ 1.2 with the leg inertia ~2.4 kg m^2 at 1640 N m/rad"}
damping_hip2: {value: 56.911155151030471, unit: N*m*s/rad, note: "human-like gait search (cpg_human.yaml: 89.0105). human-like gait search (cpg_human.yaml: 128.428). human-like gait search (cpg_human.yaml: 155.635). human-like gait search (cpg_human.yaml: 169.422). human-like gait search (cpg_human.yaml: 194.983). human-like gait search (cpg_tf19_start.yaml: 140.106). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 168.20952342442996). human-like gait search (cpg_walk.yaml: 148). coupled-model tuning (cpg.yaml: 10.0): = damping_hip1"}
damping_knee: {value: 5.0, unit: N*m*s/rad, note: "human-like gait search (cpg_human.yaml: 58.2332). human-like gait search (cpg_human.yaml: 47.9256). human-like gait search (cpg_human.yaml: 48.742). human-like gait search (cpg_human.yaml: 47.5351). human-like gait search (cpg_human.yaml: 46.2506). human-like gait search (cpg_tf19_start.yaml: 30.2293). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 28.75558289108503). human-like gait search (cpg_walk.yaml: 19.699999999999999). coupled-model tuning (cpg.yaml: 3.0): about 0.8 of critical at k_min_knee"}
damping_ankle: {value: 23.436031470604004, unit: N*m*s/rad, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 8.86221). human-like gait search (cpg_human.yaml: 8.17226). human-like gait search (cpg_human.yaml: 7.8591). human-like gait search (cpg_human.yaml: 7.15869). human-like gait search (cpg_human.yaml: 9.35179). human-like gait search (cpg_human.yaml: 16.2732). human-like gait search (cpg_tf19_start.yaml: 20.3061). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 18.793927444522293). human-like gait search (cpg_walk.yaml: 9.9000000000000004). coupled-model tuning (cpg.yaml: 1.5): about 2 x critical at k_min_ankle (foot inertia ~0.026 kg m^2)"}
# ---- sensory feedback F_eed (the paper leaves it undefined; docs/cpg.md "Feedback") ---------
fb_hip_angle: {value: 0.0, unit: 1/rad, note: "Taga-style hip-angle feedback, -g theta_hip on e (flexor), +g on f, for both hips. Off by default: with ideal tracking g = 0.25/rad already shortens the period by 14 % (it lowers the effective a), so the claimed 1.196 s would not hold; set it when the CPG is tuned together with the mechanics"}
fb_contact_hip: {value: 0.0, unit: "1", note: "ipsilateral foot contact (0..1) excites the hip extensor f and inhibits e (stance extension). Off by default for the same reason: 0.1 shortens the period by 11 % with ideal tracking"}
fb_contact_stiffness: {value: 0.062341710715063822, unit: "1", note: "human-like gait search (cpg_human.yaml: 0.018729). human-like gait search (cpg_human.yaml: 0.0457511). human-like gait search (cpg_human.yaml: 0.0655093). human-like gait search (cpg_human.yaml: 0.0571259). human-like gait search (cpg_human.yaml: 0.21551). human-like gait search (cpg_tf19_start.yaml: 0.0514737). human-like gait search (docs/results/human_gait/search/cpg_human.yaml: 0.078997958006838662). human-like gait search (cpg_walk.yaml: 0.20000000000000001). foot contact excites the e (high-stiffness) neuron of the stiffness pairs: hip_k from foot k, knee and ankle from the healthy foot (load-driven stance stiffening). Acts only on the stiffness network, so the rhythm is unchanged; with ideal tracking 0.2 moves the onsets by at most 0.3 rad"}

# ---- what this network produces with zero feedback (checked by tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims) --
# Phases: lags behind hip1 in (-pi, pi], between upward crossings of each theta_ref's cycle mean.
claimed_period: {value: 1.455, unit: s, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_phase_hip2: {value: 3.1416, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_phase_knee: {value: -1.702, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_phase_ankle: {value: 2.250, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_amplitude_hip1: {value: 0.3098, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_amplitude_hip2: {value: 0.3164, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_amplitude_knee: {value: 0.4938, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_amplitude_ankle: {value: 0.1004, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_midrange_hip1: {value: 0.249, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_midrange_hip2: {value: 0.127, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_midrange_knee: {value: 0.549, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_midrange_ankle: {value: 0.170, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_phase_hip1: {value: 1.500, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_phase_hip2: {value: -1.641, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_phase_knee: {value: 0.086, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_phase_ankle: {value: 2.629, unit: rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_peak_hip1: {value: 1426.7, unit: N*m/rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_peak_hip2: {value: 1777.5, unit: N*m/rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_peak_knee: {value: 1241.7, unit: N*m/rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
claimed_stiffness_peak_ankle: {value: 787.7, unit: N*m/rad, note: "measured for this network with zero feedback (tests/test_matsuoka_cpg.cpp, WalkingNetworkClaims)"}
# Stiffness-proportional damping (docs/cpg.md section 12): c_j = damping_j + damping_per_stiffness_j k_j.
damping_per_stiffness_hip1: {value: 0.0, unit: s, note: "Eq. (12)'s constant damping only"}
damping_per_stiffness_hip2: {value: 0.0, unit: s, note: "Eq. (12)'s constant damping only"}
damping_per_stiffness_knee: {value: 0.04, unit: s, note: "the part of the knee's damping that scales with its stiffness"}
damping_per_stiffness_ankle: {value: 0.036340451252980098, unit: s, note: "human-like gait search (cpg_start_low_swing_damping.yaml: 0). the part of the ankle's damping that scales with its stiffness"}
