// The schema of a case file, generic level. Units are part of the key names (see schema.hpp).
#include "quakerail/io/case_file.hpp"
#include "quakerail/railway/input.hpp"

#include "parts_input.hpp"

namespace quakerail::io {

namespace {

const Schema kSineSchema{
    "motion sine",
    "N-cycle displacement sine d(t) = A sin(2 pi f (t - t0)) for t0 <= t <= t0 + N/f, else 0.",
    {
        enumeration("axis", {"x", "y", "z"}).def("y").doc("world axis of the displacement"),
        number("amplitude_m", "m").doc("displacement amplitude A; required unless amplitude_mm is given"),
        number("amplitude_mm", "mm").doc("the amplitude in millimetres instead (as in excitation.sine); give one of the two"),
        number("frequency_hz", "Hz").min_exclusive(0).max(100).required().doc("frequency f"),
        number("cycles").min_exclusive(0).max(1e6).def("5").doc("number of periods N"),
        number("start_s", "s").min(0).def("0").doc("start time t0"),
        enumeration("start", {"co_moving", "at_rest", "tapered"}).def("co_moving").doc("co_moving: the bodies move with the base when the sine starts (no velocity jump; uniform drift -A w t added); at_rest: literal sine from rest (velocity jump A w); tapered: half-cosine ramp over the first and last period"),
    }};

const Schema kMotionSchema{
    "motion",
    "A prescribed displacement (sum of its components) that moves a prescribed body.",
    {
        string("name").required().doc("name used by bodies[].motion"),
        map_list("sines", &kSineSchema).doc("sine components"),
    }};

const Schema kBodySchema{
    "body",
    "A rigid body. `free`: 6 DOF (x y z roll pitch yaw, Z-Y-X Cardan angles); `wheelset`: 5 DOF "
    "with the spin about the body Y axis locked; `prescribed`: moves by its motion (ground, bridge).",
    {
        string("name").required().doc("unique body name"),
        enumeration("kind", {"free", "wheelset", "prescribed"}).def("free").doc("degrees of freedom"),
        number("mass_kg", "kg").min_exclusive(0).doc("mass (required unless prescribed)"),
        vec3("inertia_kgm2", "kg*m^2").min_exclusive(0).doc("principal moments Ixx, Iyy, Izz about the CG in body axes (required unless prescribed)"),
        vec3("inertia_products_kgm2", "kg*m^2").def("[0, 0, 0]").doc("products of inertia Ixy, Ixz, Iyz"),
        vec3("position_m", "m").def("[0, 0, 0]").doc("reference CG position in world axes"),
        vec3("angles_rad", "rad").def("[0, 0, 0]").min(-3.2).max(3.2).doc("reference roll, pitch, yaw"),
        vec3("velocity_mps", "m/s").def("[0, 0, 0]").doc("initial CG velocity (initial_state: reference)"),
        vec3("angular_velocity_radps", "rad/s").def("[0, 0, 0]").doc("initial angular velocity in body axes (initial_state: reference)"),
        string("motion").doc("name of the motion of a prescribed body (none: fixed)"),
    }};

const Schema kSpringDamperSchema{
    "spring_damper",
    "Linear spring-damper between two points, per axis of the frame of body `frame`: "
    "f = preload + K (r - r0) + C dr/dt, with r the position of point b relative to point a; "
    "positive components pull the points together (tension positive).",
    {
        string("name").required().doc("element name (outputs)"),
        string("body_a").required().doc("first body"),
        vec3("point_a_m", "m").def("[0, 0, 0]").doc("attachment on body_a, body axes from its CG"),
        string("body_b").required().doc("second body"),
        vec3("point_b_m", "m").def("[0, 0, 0]").doc("attachment on body_b, body axes from its CG"),
        string("frame").doc("body whose axes define K, C and the output (default: body_a)"),
        vec3("stiffness_N_per_m", "N/m").min(0).def("[0, 0, 0]").doc("stiffness per axis"),
        vec3("damping_Ns_per_m", "N*s/m").min(0).def("[0, 0, 0]").doc("damping per axis"),
        vec3("preload_N", "N").def("[0, 0, 0]").doc("force at the reference pose (e.g. air-spring load: negative z pushes apart)"),
        boolean("implicit").def("true").doc("in the implicit part of an ImEx split"),
    }};

const Schema kMultilinearSchema{
    "multilinear_spring",
    "Force-stroke spring (stopper, bump stop, buffer): F(s) interpolates the points linearly and "
    "extends the end segments; interior points are events (unless solver.locate_spring_breakpoints is false). Tension positive: F > 0 resists "
    "extension.",
    {
        string("name").required().doc("element name"),
        string("body_a").required().doc("first body"),
        vec3("point_a_m", "m").def("[0, 0, 0]").doc("attachment on body_a"),
        string("body_b").required().doc("second body"),
        vec3("point_b_m", "m").def("[0, 0, 0]").doc("attachment on body_b"),
        enumeration("measure", {"axis", "distance"}).def("axis").doc("stroke along an axis, or change of the point-to-point distance"),
        string("frame").doc("body whose axes hold `axis` (default: body_a)"),
        vec3("axis").def("[1, 0, 0]").doc("stroke direction in the frame (measure: axis)"),
        number_list("stroke_m", "m").required().doc("strokes of the points, strictly increasing, >= 2"),
        number_list("force_N", "N").required().doc("forces at the points"),
        boolean("implicit").def("true").doc("in the implicit part of an ImEx split"),
    }};

const Schema kWindowedDamperSchema{
    "windowed_damper",
    "Linear damper F = c ds/dt whose force is exactly zero while the stroke is outside the window "
    "(pressure relief); the window edges are events.",
    {
        string("name").required().doc("element name"),
        string("body_a").required().doc("first body"),
        vec3("point_a_m", "m").def("[0, 0, 0]").doc("attachment on body_a"),
        string("body_b").required().doc("second body"),
        vec3("point_b_m", "m").def("[0, 0, 0]").doc("attachment on body_b"),
        enumeration("measure", {"axis", "distance"}).def("distance").doc("stroke along an axis, or hinge-to-hinge length change"),
        string("frame").doc("body whose axes hold `axis` (default: body_a)"),
        vec3("axis").def("[1, 0, 0]").doc("stroke direction in the frame (measure: axis)"),
        number("damping_Ns_per_m", "N*s/m").min(0).required().doc("damping coefficient c"),
        number("window_lo_m", "m").def("-0.04").doc("lower window edge"),
        number("window_hi_m", "m").def("0.04").doc("upper window edge"),
        boolean("implicit").def("true").doc("in the implicit part of an ImEx split"),
    }};

const Schema kSplitSchema{
    "split",
    "Which body terms go to the implicit part of an ImEx run (elements say so themselves).",
    {
        enumeration("kinematics", {"implicit", "explicit"}).def("implicit").doc("dq/dt = map(q) v"),
        enumeration("gravity", {"implicit", "explicit"}).def("explicit").doc("gravity forces"),
        enumeration("gyroscopic", {"implicit", "explicit"}).def("explicit").doc("w x I w and velocity-product terms"),
    }};

const Schema kSolverSchema{
    "solver",
    "Time integration. Schemes: imex (ARKODE ARKStep additive RK), dirk (ARKStep, all implicit), "
    "erk (ARKODE ERKStep), cd (explicit central difference, LS-DYNA style).",
    {
        enumeration("scheme", {"imex", "dirk", "erk", "cd"}).def("imex").doc("integration scheme"),
        number("rtol").min_exclusive(0).max(0.1).def("1e-6").doc("relative tolerance"),
        number("atol_position_m", "m").min_exclusive(0).def("1e-7").doc("absolute tolerance of positions (and angles in rad)"),
        number("atol_velocity_mps", "m/s").min_exclusive(0).def("1e-5").doc("absolute tolerance of velocities (and rates in rad/s)"),
        number("atol_internal").min_exclusive(0).def("1e-8").doc("absolute tolerance of internal states"),
        number("max_step_s", "s").min(0).def("0").doc("largest step, 0 = no limit"),
        number("initial_step_s", "s").min(0).def("0").doc("first step, 0 = estimated"),
        integer("max_steps").min(1).def("50000000").doc("steps allowed per run"),
        enumeration("imex_table", {"ARK324L2SA", "ARK436L2SA", "ARK437L2SA", "ARK548L2SA", "ARK548L2SAb"}).def("ARK436L2SA").doc("ARK pair for imex"),
        string("dirk_table").def("ARK436L2SA").doc("DIRK table for dirk: an ARK name above or an ARKODE DIRK name without the ARKODE_ prefix (e.g. SDIRK_5_3_4)"),
        string("erk_table").def("DORMAND_PRINCE_7_4_5").doc("ARKODE ERK table name without the ARKODE_ prefix"),
        integer("jacobian_max_age_steps").min(1).def("20").doc("steps between Jacobian updates"),
        boolean("jacobian_reuse_on_retry").def("true").doc("imex/dirk: a step retried after a Newton failure keeps the Jacobian just evaluated in the failed attempt (once per step; docs/solvers.md)"),
        boolean("jacobian_partial_refresh").def("true").doc("imex/dirk, trains: a new Jacobian rewrites only the cars whose modes or contact regimes changed since their last refresh or that are older than jacobian_max_age_steps (docs/solvers.md)"),
        integer("max_error_test_failures").min(1).max(100).def("20").doc("adaptive schemes: error-test failures allowed in one step before the run fails (ARKODE's default: 7)"),
        integer("max_nonlinear_iters").min(0).max(50).def("6").doc("imex/dirk: Newton iterations per stage before a convergence failure, 0 = ARKODE's default (3); docs/solvers.md"),
        integer("predictor").min(-1).max(5).def("3").doc("imex/dirk: ARKODE predictor method for the Newton initial guess (0 trivial, 3 cutoff order, ... 5), -1 = ARKODE's default (0); docs/solvers.md"),
        boolean("locate_spring_breakpoints").def("true").doc("the breakpoints of multilinear springs (stoppers) are events where the step ends; false: the adaptive step passes them under its error control, the segment following the stroke (docs/solvers.md \"Events\")"),
        boolean("deduce_implicit_rhs").def("false").doc("imex/dirk: stage derivatives of the implicit part from the Newton solution, not a new evaluation (docs/solvers.md)"),
        number("cd_step_s", "s").min(0).def("0").doc("central-difference step, 0 = cd_safety x stable step"),
        number("cd_safety").min_exclusive(0).max(1).def("0.9").doc("fraction of the stable step (LS-DYNA TSSFAC)"),
        map("split", &kSplitSchema).doc("ImEx split of the body terms"),
    }};

const Schema kTimeSchema{
    "time",
    "Simulated interval and output sampling.",
    {
        number("end_s", "s").min_exclusive(0).max(1e5).required().doc("end time"),
        number("output_dt_s", "s").min_exclusive(0).def("0.01").doc("output interval"),
    }};

// Outputs: channel groups, format and rate (docs/outputs.md; read by output_options.cpp).
const Schema kOutputsSchema{
    "outputs",
    "What a run writes (docs/outputs.md): the channel groups of the time series and where the derived channels are measured.",
    {
        string_list("groups").def("[bodies, section, floor, elements, couplers, wheels, safety]").doc("channel groups written, any of: bodies, section, floor, elements, couplers, wheels, safety (docs/outputs.md)"),
        enumeration("format", {"csv", "hdf5", "both"}).def("csv").doc("timeseries.csv, timeseries.h5 (HDF5: one compressed dataset per group, units as attributes) or both"),
        number("dt_s", "s").min_exclusive(0).doc("output interval; replaces time.output_dt_s when given"),
        number("floor_height_m", "m").min(0).max(5).def("1.3").doc("height above rail top of the carbody floor points above each bogie centre (group floor) [assumed: Shinkansen floor about 1.3 m]"),
    }};

// Railway level: contact, derailment criteria and the train (vehicle, track and excitation
// schemas come from the railway layer).
const Schema kContactSchema{
    "contact",
    "Wheel/rail and wheel/slab contact (docs/contact.md).",
    {
        string("wheel_profile").def("\"\"").doc("wheel profile file (.prw or two columns), relative to the case file; empty: analytic S1002"),
        string("rail_profile").def("\"\"").doc("rail profile file (.prr or two columns), relative to the case file; empty: bundled UIC60 canted 1:40"),
        boolean("rail_profile_canted").def("true").doc("the rail profile file already includes the rail inclination"),
        number("flange_back_mm", "mm").min(1000).max(1600).def("1360").doc("back-to-back distance of the wheels (pub: 1360 mm)"),
        number("strip_width_mm", "mm").min(0.5).max(10).def("2").doc("width of the wheel-profile strips"),
        number("friction_coefficient").min(0).max(2).def("0.3").doc("Coulomb coefficient wheel/rail and wheel/slab (seed paper: 0.3)"),
        number("slab_half_width_m", "m").min_exclusive(0).def("1.17").doc("slab-top extent either side of the centreline for the wheel strips; unless set, half of `viaduct.slab_width_m` when the viaduct is on (1.17 m), this default when it is off"),
    }};

const Schema kViaductSchema{
    "viaduct",
    "The post-derailment world (docs/contact.md, \"Part contact\"): the double-track slab-track viaduct cross-section under each car (slab, CA mortar, roadbed, deck, parapets, the adjacent track), the rails' whole cross-section, and the vehicle parts that can touch them (full wheels, axle boxes, gear cases, bogie frames, carbody). Heights from the slab top, lateral positions from the track centreline; numbers labelled in docs/reference_data.md.",
    {
        boolean("enabled").def("true").doc("part contact on (false: only the wheel strips touch anything)"),
        number("slab_width_m", "m").min(0.5).max(5).def("2.34").doc("track slab width [pub (recalled): 2340 mm]"),
        number("slab_thickness_m", "m").min(0.05).max(1).def("0.16").doc("track slab thickness [pub (recalled): 160 mm]"),
        number("mortar_thickness_m", "m").min(0.005).max(0.5).def("0.05").doc("CA mortar layer [pub (typical): 50 mm]"),
        number("roadbed_width_m", "m").min(0.5).max(6).def("2.54").doc("concrete roadbed width [assumed]"),
        number("roadbed_thickness_m", "m").min(0.05).max(2).def("0.30").doc("concrete roadbed thickness [assumed]"),
        number("parapet_inner_y_m", "m").min(1.8).max(10).def("3.0").doc("inner face of the parapet on the +Y side [assumed]"),
        number("parapet_height_m", "m").min(0).max(6).def("2.0").doc("parapet / sound barrier height above rail top [assumed]"),
        number("adjacent_track_y_m", "m").min(-10).max(-3).def("-4.3").doc("centre of the adjacent track [pub: 4.3 m track centre distance]"),
        number("far_parapet_inner_y_m", "m").min(-20).max(-4).def("-7.3").doc("inner face of the far parapet [assumed]"),
        number("steel_steel_mu").min(0).max(2).def("0.3").doc("Coulomb coefficient of vehicle parts on rails [pub: seed paper 0.3]"),
        number("steel_concrete_mu").min(0).max(2).def("0.5").doc("Coulomb coefficient of vehicle parts on concrete [assumed: 0.4-0.6]"),
        number("steel_steel_modulus_N_per_m3", "N/m^3").min_exclusive(0).def("1e11").doc("contact pressure per unit penetration, parts on rails [assumed]"),
        number("steel_concrete_modulus_N_per_m3", "N/m^3").min_exclusive(0).def("5e9").doc("contact pressure per unit penetration, parts on concrete [assumed]"),
        number("damping_time_s", "s").min(0).max(0.1).def("1e-3").doc("Kelvin-Voigt damping time of the part contacts [assumed]"),
    }};

const Schema kDerailmentSchema{
    "derailment",
    "Derailment criteria, per wheel, measured at rail level: the bottom of the wheel's taping-line circle (fixed in the wheelset) against the rail's top point (fixed in the rail), relative to the settled pose; channels `*.dy_rel_m` (lateral) and `*.dz_rel_m` (vertical: wheel lift positive, drop negative).",
    {
        number("lateral_limit_mm", "mm").min_exclusive(0).def("70").doc("|relative lateral wheel/rail displacement at rail level| criterion (seed paper: 70 mm)"),
        number("drop_limit_mm", "mm").min_exclusive(0).def("50").doc("wheel fallen off the rail: relative vertical displacement at rail level below minus this"),
        boolean("stop_at_first").def("false").doc("end the run at the first criterion reached"),
    }};

const Schema kCouplerSchema{
    "coupler",
    "Coupler between neighbouring carbodies: bilinear buffer spring on each carbody (stiffer in extension) and a rigid bar hinged to both buffer heads (seed paper Fig. 4-5; numbers assumed).",
    {
        number("height_m", "m").def("1.0").doc("bar height above rail"),
        number("compression_stiffness_N_per_m", "N/m").min(0).def("2.0e6").doc("buffer stiffness in compression"),
        number("extension_stiffness_N_per_m", "N/m").min(0).def("6.0e6").doc("buffer stiffness in extension"),
    }};

const Schema kYawDamperSchema{
    "yaw_damper",
    "Two inter-car yaw dampers per car joint: damper with pressure relief (no force beyond the relief stroke) in parallel with a stopper spring (seed paper Fig. 6-7).",
    {
        number("damping_Ns_per_m", "N*s/m").min(0).def("2.0e5").doc("damping coefficient"),
        number("relief_mm", "mm").min_exclusive(0).def("40").doc("no damping force while |stroke| exceeds this"),
        number("stopper_mm", "mm").min_exclusive(0).def("300").doc("stopper acts beyond this stroke"),
        number("stopper_stiffness_N_per_m", "N/m").min(0).def("5.0e6").doc("stopper stiffness"),
        number("lateral_m", "m").min(0).def("1.2").doc("hinges at +-this from the centreline"),
        number("height_m", "m").def("1.3").doc("hinge height above rail"),
    }};

const Schema kTrainSchema{
    "train",
    "Cars in a row along -X (car 1 in front), each on its own track section; members between neighbours.",
    {
        integer("cars").min(1).max(32).def("1").doc("number of cars"),
        number("car_spacing_m", "m").min_exclusive(0).def("26.0").doc("distance between car centres"),
        number_list("excited_cars").doc("cars whose track section moves with the excitation (default: all); e.g. [1] = lead car only"),
        map("coupler", &kCouplerSchema).doc("couplers"),
        map("yaw_damper", &kYawDamperSchema).doc("inter-car yaw dampers"),
    }};

const Schema kCaseInfoSchema{
    "case",
    "What the case is.",
    {
        string("name").required().doc("short name"),
        string("description").def("\"\"").doc("what it models and what to expect"),
    }};

const Schema kCaseSchema{
    "case file",
    "A simulation case: the railway level (vehicle, track, excitation, contact, derailment, train) and/or the generic multibody level (bodies, elements, motions). A case with `vehicle` or `train` builds the cars; generic bodies and elements are added to them.",
    {
        map("case", &kCaseInfoSchema).required().doc("name and description"),
        map("time", &kTimeSchema).required().doc("interval and outputs"),
        map("outputs", &kOutputsSchema).doc("channel groups and output format (docs/outputs.md)"),
        map("solver", &kSolverSchema).doc("integration"),
        enumeration("initial_state", {"equilibrium", "reference"}).def("equilibrium").doc("settle under gravity first, or start at the reference pose with the given velocities"),
        vec3("gravity_mps2", "m/s^2").def("[0, 0, -9.80665]").doc("gravitational acceleration in world axes"),
        map_list("motions", &kMotionSchema).doc("prescribed motions"),
        map("vehicle", &railway::vehicle_case_schema()).doc("railway level: the car, from a vehicle file and/or keys (docs/vehicle_model.md)"),
        map("track", &railway::track_schema()).doc("railway level: rails, fasteners, slab"),
        map("excitation", &railway::excitation_schema()).doc("railway level: motion of the excited track sections"),
        map("viaduct_response", &railway::viaduct_response_schema()).doc("railway level: each section a deck on an equivalent SDOF structure driven by the excitation (docs/viaduct_response.md)"),
        map("contact", &kContactSchema).doc("railway level: wheel/rail and wheel/slab contact"),
        map("derailment", &kDerailmentSchema).doc("railway level: derailment criteria"),
        map("viaduct", &kViaductSchema).doc("railway level: viaduct cross-section and part contact after derailment"),
        map("parts", &parts_schema()).doc("railway level: further track and vehicle parts (guards, stoppers, guides, meshes) and material pairs"),
        map("train", &kTrainSchema).doc("railway level: number of cars and inter-car members"),
        map_list("bodies", &kBodySchema).doc("rigid bodies (generic level; added to the railway level's)"),
        map_list("spring_dampers", &kSpringDamperSchema).doc("linear spring-dampers"),
        map_list("multilinear_springs", &kMultilinearSchema).doc("stoppers, bump stops, buffers"),
        map_list("windowed_dampers", &kWindowedDamperSchema).doc("dampers with a relief window"),
    }};

// The examples of the reference; tests/cli/doc_examples.py writes each ```yaml block that starts
// with `# NAME.yaml` to NAME.yaml and runs every command of the ```bash blocks.
constexpr const char* kExamples = R"(## Examples

A complete case of the generic level: a 1000 kg mass on a spring-damper over a base shaken
laterally (two cycles of a 1 Hz, 50 mm sine).

```yaml
# mass_on_base.yaml
case:
  name: mass_on_base
  description: a mass on a spring-damper over a laterally shaken base
time:
  end_s: 3.0
  output_dt_s: 0.01
motions:
  - name: shake
    sines:
      - {axis: y, amplitude_m: 0.05, frequency_hz: 1.0, cycles: 2, start_s: 0.2}
bodies:
  - name: base
    kind: prescribed
    motion: shake
  - name: mass
    kind: free
    mass_kg: 1000
    inertia_kgm2: [200, 200, 200]
    position_m: [0, 0, 1.0]
spring_dampers:
  - name: mount
    body_a: base
    point_a_m: [0, 0, 0.5]
    body_b: mass
    point_b_m: [0, 0, -0.5]
    stiffness_N_per_m: [4.0e4, 4.0e4, 1.0e6]
    damping_Ns_per_m: [1.0e3, 1.0e3, 1.0e4]
    preload_N: [0, 0, -9806.65]
```

Checking and running it, overriding keys from the command line, and the bundled cases:

```bash
quakerail check mass_on_base.yaml
quakerail run mass_on_base.yaml -o out/mass --set spring_dampers.mount.stiffness_N_per_m=[2.0e4,2.0e4,1.0e6]
quakerail run mass_on_base.yaml -o out/mass_heavy --set bodies.mass.mass_kg=1500 --set "motions[0].sines[0].frequency_hz=0.8"
quakerail check cases/single_car_sine_0p5Hz_520mm.yaml --set derailment.lateral_limit_mm=60
quakerail run cases/single_car_sine_2Hz.yaml -o out/single_car_2Hz --set time.end_s=0.5 --set outputs.format=both
quakerail schema > case_file.md
```

)";

}  // namespace

const Schema& case_schema() { return kCaseSchema; }

std::string case_reference_markdown() {
  return "<!-- Generated by `quakerail schema` from src/io/case_schema.cpp; do not edit. -->\n"
         "# Case-file reference\n\n"
         "Case files are YAML. Every value is a plain number, string or list; the unit of a number is\n"
         "part of its key (`mass_kg`, `stiffness_N_per_m`, `amplitude_mm`) and repeated in the tables\n"
         "below. Internally everything is SI; a non-SI key (mm, deg) is converted once when read.\n"
         "Unknown keys, wrong types and out-of-range values are errors that name file:line:column,\n"
         "the key, the allowed range and the unit; all errors of a file are reported together.\n"
         "Any key can be overridden from the command line with `--set KEY=VALUE` (dotted path,\n"
         "list elements by index `bodies[1].mass_kg` or by name `bodies.mass.mass_kg`).\n\n" +
         std::string(kExamples) + schema_markdown(kCaseSchema, 2);
}

}  // namespace quakerail::io
