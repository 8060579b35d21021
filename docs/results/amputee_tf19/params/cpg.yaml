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
tau_hip1: {value: 0.1825, unit: s, note: "time constant tau_i; the period is 6.55 tau with these constants, tuned so that the network period is 1.196 s = mean of the two measured strides (1.203, 1.188 s; data/README)"}
tau_hip2: {value: 0.1825, unit: s, note: "= tau_hip1: the two hips are mirror images, locked in antiphase"}
tau_knee: {value: 0.1825, unit: s, note: "= tau_hip1: every pair has the same natural period; the phase lags come from the couplings, not from detuning (detuning locks only near the edge of the locking range, docs/cpg.md)"}
tau_ankle: {value: 0.1825, unit: s, note: "= tau_hip1, as tau_knee"}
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
w_knee_hip1: {value: 0.252, unit: "1", note: "hip1 -> knee; with wv_knee_hip1 a drive of magnitude 0.8 at the angle (5.033 rad) that puts the knee -1.634 rad behind hip1 (tuned numerically)"}
w_knee_hip2: {value: 0.0, unit: "1", note: "unused link (hip2 is -hip1; driving from hip1 alone suffices)"}
w_knee_ankle: {value: 0.0, unit: "1", note: "unused link (one-way chain)"}
w_ankle_hip1: {value: 0.0, unit: "1", note: "unused link: the ankle is driven through the knee, whose lag relative to the ankle (-2.37 rad) lies where the lag depends weakly on the weights; a direct hip1 -> ankle link would need the steep part (docs/cpg.md)"}
w_ankle_hip2: {value: 0.0, unit: "1", note: "unused link"}
w_ankle_knee: {value: -0.478, unit: "1", note: "knee -> ankle; with wv_ankle_knee a drive of magnitude 0.8 at angle 4.073 rad, tuned for an ankle lag of 2.284 rad behind hip1"}
wv_hip1_hip2: {value: 0.0, unit: "1", note: "unused"}
wv_hip2_hip1: {value: 0.0, unit: "1", note: "unused"}
wv_hip1_knee: {value: 0.0, unit: "1", note: "unused"}
wv_hip1_ankle: {value: 0.0, unit: "1", note: "unused"}
wv_hip2_knee: {value: 0.0, unit: "1", note: "unused"}
wv_hip2_ankle: {value: 0.0, unit: "1", note: "unused"}
wv_knee_hip1: {value: -0.759, unit: "1", note: "quadrature part of the hip1 -> knee drive (see w_knee_hip1)"}
wv_knee_hip2: {value: 0.0, unit: "1", note: "unused"}
wv_knee_ankle: {value: 0.0, unit: "1", note: "unused"}
wv_ankle_hip1: {value: 0.0, unit: "1", note: "unused"}
wv_ankle_hip2: {value: 0.0, unit: "1", note: "unused"}
wv_ankle_knee: {value: -0.642, unit: "1", note: "quadrature part of the knee -> ankle drive (see w_ankle_knee)"}
# Output theta_ref_j = clamp(offset_j + amplitude_j * x_j, -pi/2, pi/2). Targets: the measured
# range of each joint over the two strides of data/gait_primary.csv (ankle: +-15 deg, see note).
offset_hip1: {value: 0.127, unit: rad, note: "midrange of the measured thigh angle, (23.6 - 9.0)/2 = 7.3 deg"}
offset_hip2: {value: 0.127, unit: rad, note: "= offset_hip1 (the stump hip reproduces the contralateral healthy pattern)"}
offset_knee: {value: 0.614, unit: rad, note: "midrange of the measured knee angle, (5.5 + 64.9)/2 = 35.2 deg"}
offset_ankle: {value: 0.025, unit: rad, note: "midrange of the measured ankle angle, (-18.5 + 21.3)/2 = 1.4 deg"}
amplitude_hip1: {value: 0.651, unit: rad, note: "rad per unit x; the pair's x swings +-0.438, so theta_ref = offset +-0.285 rad (16.3 deg = half the measured range)"}
amplitude_hip2: {value: 0.651, unit: rad, note: "= amplitude_hip1"}
amplitude_knee: {value: 1.061, unit: rad, note: "x_knee swings +-0.488: +-0.518 rad (29.7 deg), i.e. 5.5-64.9 deg as measured"}
amplitude_ankle: {value: 0.428, unit: rad, note: "x_ankle swings +-0.612: +-0.262 rad = +-15 deg, between the measured fundamental (10.8 deg) and half-range (19.9 deg, set by the brief push-off spike)"}

# ---- stiffness network (Eq. 13) -----------------------------------------------------------
beta_s: {value: 2.5, unit: "1", note: "as beta"}
mutual_inhibition_s: {value: 2.2, unit: "1", note: "as mutual_inhibition"}
tonic_input_s: {value: 1.0, unit: "1", note: "u^s (paper); scale absorbed by k_gain_*"}
adaptation_ratio_s: {value: 1.0, unit: "1", note: "Eq. (13) uses tau_i^s for u and v: ratio 1"}
tau_s_hip1: {value: 0.1825, unit: s, note: "= tau_hip1: natural period equal to the rhythm it is locked to"}
tau_s_hip2: {value: 0.1825, unit: s, note: "= tau_hip1"}
tau_s_knee: {value: 0.1825, unit: s, note: "= tau_hip1"}
tau_s_ankle: {value: 0.1825, unit: s, note: "= tau_hip1"}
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
w_s_from_trajectory_knee: {value: -0.746, unit: "1", note: "x_knee into stiffness pair knee (angle 2.772 rad)"}
wv_s_from_trajectory_knee: {value: 0.289, unit: "1", note: "xv_knee into stiffness pair knee"}
w_s_from_trajectory_ankle: {value: 0.782, unit: "1", note: "x_ankle into stiffness pair ankle (angle -0.2104 rad)"}
wv_s_from_trajectory_ankle: {value: -0.167, unit: "1", note: "xv_ankle into stiffness pair ankle"}
# k_j = k_min_j + k_gain_j * max(0, u^s_e,j). Order of magnitude of human quasi-stiffness in
# level walking, 70 kg subject (docs/cpg.md): hip ~1-3, knee ~2-4, ankle ~4-6 N m/rad/kg.
k_min_hip1: {value: 60.0, unit: N*m/rad, note: "floor in the low-stiffness half cycle: a hip with no stiffness cannot swing the leg"}
k_min_hip2: {value: 60.0, unit: N*m/rad, note: "= hip1"}
k_min_knee: {value: 20.0, unit: N*m/rad, note: "the swing knee is nearly passive"}
k_min_ankle: {value: 30.0, unit: N*m/rad, note: "holds the swing foot near its reference"}
k_gain_hip1: {value: 300.0, unit: N*m/rad, note: "peak u^s_e = 0.467, so k_hip peaks at 200 N m/rad (2.9 N m/rad/kg)"}
k_gain_hip2: {value: 300.0, unit: N*m/rad, note: "= hip1"}
k_gain_knee: {value: 398.0, unit: N*m/rad, note: "peak u^s_e = 0.578: k_knee peaks at 250 N m/rad (3.6 N m/rad/kg, stance)"}
k_gain_ankle: {value: 503.0, unit: N*m/rad, note: "peak u^s_e = 0.636: k_ankle peaks at 350 N m/rad (5 N m/rad/kg, mid/late stance)"}
# Eq. (12) damping c_j: about 0.2-0.5 of critical at k_min with the limb inertia about the joint.
damping_hip1: {value: 10.0, unit: N*m*s/rad, note: "leg about the hip I ~ 2.4 kg m^2: zeta = c/(2 sqrt(k I)) = 0.42 at k_min, 0.23 at peak"}
damping_hip2: {value: 10.0, unit: N*m*s/rad, note: "stump + prosthesis about the hip, I ~ 1.5 kg m^2: zeta 0.53-0.29"}
damping_knee: {value: 3.0, unit: N*m*s/rad, note: "shank + foot about the knee, I ~ 0.37 kg m^2: zeta 0.55 at k_min, 0.16 at peak"}
damping_ankle: {value: 1.5, unit: N*m*s/rad, note: "foot about the ankle, I ~ 0.026 kg m^2: zeta 0.85 at k_min, 0.25 at peak"}

# ---- sensory feedback F_eed (the paper leaves it undefined; docs/cpg.md "Feedback") ---------
fb_hip_angle: {value: 0.0, unit: 1/rad, note: "Taga-style hip-angle feedback, -g theta_hip on e (flexor), +g on f, for both hips. Off by default: with ideal tracking g = 0.25/rad already shortens the period by 14 % (it lowers the effective a), so the claimed 1.196 s would not hold; set it when the CPG is tuned together with the mechanics"}
fb_contact_hip: {value: 0.0, unit: "1", note: "ipsilateral foot contact (0..1) excites the hip extensor f and inhibits e (stance extension). Off by default for the same reason: 0.1 shortens the period by 11 % with ideal tracking"}
fb_contact_stiffness: {value: 0.2, unit: "1", note: "foot contact excites the e (high-stiffness) neuron of the stiffness pairs: hip_k from foot k, knee and ankle from the healthy foot (load-driven stance stiffening). Acts only on the stiffness network, so the rhythm is unchanged; with ideal tracking 0.2 moves the onsets by at most 0.3 rad"}

# ---- what this network produces with zero feedback (checked by tests/test_matsuoka_cpg.cpp) --
# Phases: lags behind hip1 in (-pi, pi], between upward crossings of each theta_ref's cycle mean.
claimed_period: {value: 1.1955, unit: s, note: "target: mean measured stride 1.196 s (1.203, 1.188 s); natural_period() predicts 1.1935 s (-0.2 %)"}
claimed_phase_hip2: {value: 3.1416, unit: rad, note: "antiphase"}
claimed_phase_knee: {value: -1.634, unit: rad, note: "target: fundamental of the measured knee angle leads that of the thigh angle by 26.0 % of the stride"}
claimed_phase_ankle: {value: 2.284, unit: rad, note: "target: fundamental of the measured ankle angle lags the thigh's by 36.4 % of the stride"}
claimed_amplitude_hip1: {value: 0.285, unit: rad, note: "half peak-to-peak of theta_ref"}
claimed_amplitude_hip2: {value: 0.285, unit: rad, note: ""}
claimed_amplitude_knee: {value: 0.518, unit: rad, note: ""}
claimed_amplitude_ankle: {value: 0.262, unit: rad, note: ""}
claimed_midrange_hip1: {value: 0.127, unit: rad, note: "(max + min)/2 of theta_ref"}
claimed_midrange_hip2: {value: 0.127, unit: rad, note: ""}
claimed_midrange_knee: {value: 0.614, unit: rad, note: ""}
claimed_midrange_ankle: {value: 0.025, unit: rad, note: ""}
claimed_stiffness_phase_hip1: {value: 1.50, unit: rad, note: "k_hip1 rises above k_min just before heel strike of the healthy leg (heel strike is 1.80 rad after the thigh fundamental's upward crossing): hip extensors active from terminal swing"}
claimed_stiffness_phase_hip2: {value: -1.641, unit: rad, note: "hip1 + pi: heel strike of the prosthetic leg"}
claimed_stiffness_phase_knee: {value: 1.48, unit: rad, note: "5 % of the stride before heel strike (pre-activation), high through early and mid stance"}
claimed_stiffness_phase_ankle: {value: 2.43, unit: rad, note: "10 % of the stride after heel strike, high through mid and late stance (plantarflexor loading)"}
claimed_stiffness_peak_hip1: {value: 200.0, unit: N*m/rad, note: ""}
claimed_stiffness_peak_hip2: {value: 200.0, unit: N*m/rad, note: ""}
claimed_stiffness_peak_knee: {value: 250.0, unit: N*m/rad, note: ""}
claimed_stiffness_peak_ankle: {value: 350.0, unit: N*m/rad, note: ""}
