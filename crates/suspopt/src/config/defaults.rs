//! The commented configuration files that `suspopt config --default` and
//! `--default-study` print: the paper's car, bounds, road and study.

/// The built-in configuration, commented: the paper's car, bounds and step road.
pub const DEFAULT_CONFIG: &str = r#"# suspopt configuration: the paper's car (Table 1), bounds (Table 2) and step road.
# Every key is optional; a missing key keeps the value shown here. SI units throughout.

[vehicle]
model = "full-seat"             # "quarter", "half", "full" (no seat) or "full-seat"; another
                                # model has keys of its own (`suspopt models MODEL`): start
                                # its file from this line, as docs/examples/quarter.toml does
track_width = 1.45              # d, m (wheels at ±d/2)
cg_to_front_axle = 1.524        # a, m
cg_to_rear_axle = 1.156         # b, m
sprung_mass = 2160.0            # m_s, kg
pitch_inertia = 4140.0          # I_x, kg·m² (about the lateral axis)
roll_inertia = 946.0            # I_y, kg·m² (about the longitudinal axis)
seat_mass = 100.0               # m_p, kg
front_wheel_mass = 85.0         # m1 = m2, kg
rear_wheel_mass = 60.0          # m3 = m4, kg
tyre_stiffness = 200000.0       # k_t, N/m
tyre_damping = 0.0              # c_t, N·s/m (> 0 needs a ramped step)
seat_lateral_offset = 0.375     # e, m (positive to the right)
seat_longitudinal_offset = 0.234  # f, m (positive forward)
rattle_space = 0.08             # s, m: strut travel either side of static (N_SD)

# The suspension: the reference design W (Table 3), inerters and anti-roll bars (0: none).
# Parameters that are not design variables keep these values.
[suspension]
k_front = 96861.0               # k1 = k2, N/m
k_rear = 52310.0                # k3 = k4, N/m
c_front = 2460.0                # c1 = c2, N·s/m
c_rear = 2281.0                 # c3 = c4, N·s/m
k_seat = 98935.0                # k_p, N/m
c_seat = 615.0                  # c_p, N·s/m
b_front = 0.0                   # inerter, kg
b_rear = 0.0                    # inerter, kg
k_arb_front = 0.0               # anti-roll bar, N·m/rad
k_arb_rear = 0.0                # anti-roll bar, N·m/rad

# What the optimizer varies: any [suspension] key, or a [vehicle] key with its bounds.
[design]
variables = ["k_front", "k_rear", "c_front", "c_rear", "k_seat", "c_seat"]

# Design-variable bounds; a missing lower or upper keeps the default shown (inerters
# [0, 500] kg, anti-roll bars [0, 60000] N·m/rad; a [vehicle] key needs both).
[bounds]
k_front = { lower = 75000.0, upper = 100000.0 }   # k1 = k2, N/m
k_rear = { lower = 32000.0, upper = 70000.0 }     # k3 = k4, N/m
c_front = { lower = 875.0, upper = 3000.0 }       # c1 = c2, N·s/m
c_rear = { lower = 875.0, upper = 3000.0 }        # c3 = c4, N·s/m
k_seat = { lower = 90000.0, upper = 120000.0 }    # k_p, N/m
c_seat = { lower = 400.0, upper = 900.0 }         # c_p, N·s/m

[road]
speed = 20.0                    # v, m/s
kind = "step"                   # "step", "bumps", "profile" or "iso8608"
height = 0.05                   # h, m
ramp_length = 0.0               # m; 0 is an ideal step
# kind = "bumps": height = 0.05, wavelength = 20.0 (λ, m), count = 2
# kind = "profile": file = "road.csv" (distance,height or distance,left,right; relative
#                   to this file) or points = [[0.0, 0.0], [1.0, 0.02], ...] (m; or
#                   [s, left, right] for two tracks)
# kind = "iso8608": class = "C" (A–H) or gd0 = 256e-6 (m³), waviness = 2.0,
#                   band = [0.01, 10.0] (cycles/m), coherence = "isotropic"
#                   ("independent", "identical"): a random road (SPEC §7)
"#;

/// The study sections, appended to [`DEFAULT_CONFIG`] by `config --default-study`.
pub const DEFAULT_STUDY: &str = r#"
# Settings of `suspopt reproduce` and `suspopt optimize` (flags override them).
[study]
seed = 1                        # study k of a run uses seed + k
population = 200                # N
generations = 200               # per study
scheme = "sbx-pm"               # "sbx-pm" (tournament, SBX, polynomial mutation) or "paper"
knee = "distance"               # Z: "distance" (farthest below the plane through the
                                # normalised extremes; the line X–Y for two) or "utopia"
algorithm = "auto"              # "auto" (NSGA-II for 2 objectives, NSGA-III for 3 or
                                # more), "nsga2" or "nsga3"
# partitions = 12               # NSGA-III's Das–Dennis partitions (default: the most
                                # reference directions the population holds)
# The double-objective studies of `reproduce`: (comfort, safety); together they must
# minimise each of SA PA RA TF TV SD once, for the scales of the weighted study.
pairs = [["SA", "TF"], ["SA", "TV"], ["SA", "SD"], ["PA", "TF"], ["RA", "TF"]]
# Weights w_q of SNC = Σ w f/s over SA PA RA and SNS = Σ w f/s over TF TV SD; a metric
# not given weighs 1.
weights = { SA = 1.0, PA = 1.0, RA = 1.0, TF = 1.0, TV = 1.0, SD = 1.0 }

[optimize]
objectives = ["SA", "TF"]       # two or more of SA PA RA TF TV SD BA SNC SNS (peak), or of
                                # aw_SA aw_PA aw_RA av rms_SA rms_PA rms_RA rms_TF rms_TV
                                # rms_SD aw_BA rms_BA P_LO N_SD P_D on a random road (each
                                # model has its own); each may say where it is taken:
                                # CODE@SCENARIO, CODE@max, CODE@mean (over the scenarios,
                                # weighted) or CODE@ROAD (step, bumps-low, iso8608:C, …)
constraints = []                # e.g. ["SD<=0.2", "TF<=40000", "SD@laden<=0.18"]
# scales = { SA = 3.9, PA = 1.8, RA = 4.5, TF = 37000.0, TV = 4.3, SD = 0.11 }  # for SNC/SNS

# Load cases, speeds and roads (none: the study runs on [vehicle] and [road] alone). Each
# [[scenario]] has a unique name ([A-Za-z0-9_-]), and optionally a road (a --road
# spelling), a speed, vehicle overrides (any [vehicle] key) and a weight for @mean.
# The robust-design example of the docs — driver alone and laden, in town and faster,
# objectives SA@max and TF@max:
# [[scenario]]
# name = "driver"
# speed = 20.0
# [[scenario]]
# name = "driver-fast"
# speed = 30.0
# [[scenario]]
# name = "laden"
# vehicle = { sprung_mass = 2460.0, pitch_inertia = 4600.0 }
# speed = 20.0
# [[scenario]]
# name = "laden-fast"
# vehicle = { sprung_mass = 2460.0, pitch_inertia = 4600.0 }
# speed = 30.0
"#;
