/* Scenario parsing and validation: what a file says arrives in the struct with the right
 * units, every bad input is rejected with "file:line: key: why", and every preset is valid. */
#include <string.h>

#include "nt_test.h"
#include "nutate/attitude.h"
#include "nutate/scenario.h"

static nt_scenario sc;

static nt_result parse(const char *text, nt_error *err)
{
    nt_scenario_default(&sc);
    nt_result r = nt_scenario_parse(&sc, "t.ini", text, err);
    if (r == NT_OK)
        r = nt_scenario_validate(&sc, err);
    return r;
}

/* Expects text to fail with a message that starts with `prefix` and contains `word`. */
static void expect_error(const char *text, const char *prefix, const char *word)
{
    nt_error err = { 0 };
    nt_result r = parse(text, &err);
    ENSURE_MSG(r == NT_ERR_INPUT, "expected bad input for:\n%s", text);
    ENSURE_MSG(strncmp(err.message, prefix, strlen(prefix)) == 0, "message '%s' should start with '%s'", err.message,
               prefix);
    ENSURE_MSG(strstr(err.message, word) != NULL, "message '%s' should mention '%s'", err.message, word);
}

static void test_parses_interface_example_with_units(void)
{
    nt_error err = { 0 };
    const char *text = "\xEF\xBB\xBF[scenario]\r\n"
                       "title = Retrograde precession (oblate body, C > A)\r\n"
                       "duration = 20                 # s of simulated time\r\n"
                       "[body]\r\nshape = cylinder\r\nradius = 1.0\r\nlength = 0.6\r\nmass = 100\r\n"
                       "inertia = 10 10 18 ; kg m^2\r\n"
                       "[initial]\r\nomega = 0.3 0 2.0\r\n"
                       "[wheel.1]\naxis = 0 0 2\nspeed_rpm = 6000\nphase_deg = 90\n";
    ENSURE_OK(parse(text, &err), &err);
    ENSURE(strcmp(sc.title, "Retrograde precession (oblate body, C > A)") == 0);
    ENSURE_NEAR(sc.physics.duration, 20.0, 0.0);
    ENSURE(sc.physics.body.shape == NT_SHAPE_CYLINDER);
    ENSURE(sc.physics.body.has_inertia);
    ENSURE_NEAR(sc.physics.body.inertia.m[2][2], 18.0, 0.0);
    ENSURE_NEAR(sc.physics.initial.omega.z, 2.0, 0.0);
    ENSURE(sc.physics.wheel_count == 1);
    /* rpm -> rad/s and deg -> rad, exactly as defined */
    ENSURE_REL(sc.physics.wheels[0].speed, 6000.0 * 2.0 * NT_PI / 60.0, 1e-15);
    ENSURE_REL(sc.physics.wheels[0].phase, NT_PI / 2.0, 1e-15);
    ENSURE(nt_scenario_key_line(&sc, "body.mass") == 8);
    ENSURE(nt_scenario_key_line(&sc, "wheel.1.speed_rpm") == 14);
}

static void test_inertia_products_sign_convention(void)
{
    nt_error err = { 0 };
    ENSURE_OK(parse("[body]\nmass = 1\ninertia = 4 5 6 0.1 0.2 0.3\n", &err), &err);
    /* I = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]] (docs/interface.md) */
    ENSURE_NEAR(sc.physics.body.inertia.m[0][1], -0.1, 0.0);
    ENSURE_NEAR(sc.physics.body.inertia.m[1][0], -0.1, 0.0);
    ENSURE_NEAR(sc.physics.body.inertia.m[0][2], -0.2, 0.0);
    ENSURE_NEAR(sc.physics.body.inertia.m[1][2], -0.3, 0.0);
    ENSURE(sc.physics.body.shape == NT_SHAPE_AUTO); /* inertia alone: drawn as its equivalent shape */
}

static void test_euler_attitude_any_key_order(void)
{
    nt_error err = { 0 };
    ENSURE_OK(parse("[initial]\neuler_deg = 30 40 50\neuler_sequence = 123\n", &err), &err);
    nt_euler_seq seq;
    ENSURE(nt_euler_seq_parse(123, &seq));
    nt_quat q = nt_euler_to_quat(seq, nt_vec3_scale(nt_vec3_make(30, 40, 50), NT_PI / 180.0));
    ENSURE_NEAR(sc.physics.initial.attitude.w, q.w, 1e-15);
    ENSURE_NEAR(sc.physics.initial.attitude.x, q.x, 1e-15);
    ENSURE_NEAR(sc.physics.initial.attitude.z, q.z, 1e-15);
    nt_scenario first = sc;
    ENSURE_OK(parse("[initial]\neuler_sequence = 123\neuler_deg = 30 40 50\n", &err), &err);
    ENSURE_NEAR(sc.physics.initial.attitude.y, first.physics.initial.attitude.y, 0.0);
}

static void test_sections_switch_models_on(void)
{
    nt_error err = { 0 };
    ENSURE_OK(parse("[damper]\n[orbit]\naltitude = 500e3\n", &err), &err);
    ENSURE(sc.physics.damper.enabled);
    ENSURE(sc.physics.orbit.enabled);
    ENSURE_NEAR(sc.physics.orbit.radius, 6378137.0 + 500e3, 0.0);
}

static void test_set_overrides_like_the_file(void)
{
    nt_error err = { 0 };
    ENSURE_OK(parse("[body]\nmass = 5\n[wheel.1]\nmass = 0.2\n", &err), &err);
    ENSURE_OK(nt_scenario_set(&sc, "body.mass=7.5", &err), &err);
    ENSURE_NEAR(sc.physics.body.mass, 7.5, 0.0);
    ENSURE_OK(nt_scenario_set(&sc, "wheel.1.speed_rpm = 60", &err), &err);
    ENSURE_REL(sc.physics.wheels[0].speed, 2.0 * NT_PI, 1e-15);
    ENSURE(nt_scenario_set(&sc, "body.mass=heavy", &err) == NT_ERR_INPUT);
    ENSURE(strncmp(err.message, "--set: body.mass:", 17) == 0);
    ENSURE(nt_scenario_set(&sc, "body.colour=red", &err) == NT_ERR_INPUT);
    ENSURE(strstr(err.message, "unknown key") != NULL);
    ENSURE(nt_scenario_set(&sc, "nonsense", &err) == NT_ERR_INPUT);
    ENSURE_OK(nt_scenario_set(&sc, "body.mass=-1", &err), &err);
    ENSURE(nt_scenario_validate(&sc, &err) == NT_ERR_INPUT);
    ENSURE(strncmp(err.message, "--set: body.mass:", 17) == 0);
}

static void test_bad_inputs_name_file_line_key(void)
{
    expect_error("[body]\nmass = 1\ncolour = red\n", "t.ini:3: body.colour:", "unknown key");
    expect_error("[scenario]\n[bodyy]\nmass = 1\n", "t.ini:2: [bodyy]:", "unknown section");
    expect_error("[body]\nmass = 1O0\n", "t.ini:2: body.mass:", "not a number");
    expect_error("[body]\nmass = nan\n", "t.ini:2: body.mass:", "finite");
    expect_error("[body]\nmass = -3\n", "t.ini:2: body.mass:", "positive");
    expect_error("[body]\n\nsize = 1 2\n", "t.ini:3: body.size:", "3 numbers");
    expect_error("[body]\nmass = 1\ninertia = 1 1 5\n", "t.ini:3: body.inertia:", "cannot exist");
    expect_error("[body]\nmass = 1\ninertia = 1 1 1 2 0 0\n", "t.ini:3: body.inertia:", "cannot exist");
    expect_error("[initial]\nattitude = 1 1 0 0\n", "t.ini:2: initial.attitude:", "norm");
    expect_error("[initial]\neuler_sequence = 112\n", "t.ini:2: initial.euler_sequence:", "Euler sequence");
    expect_error("[initial]\nframe = lvlh\n", "t.ini:2: initial.frame:", "orbit");
    expect_error("[scenario]\nduration = 0\n", "t.ini:2: scenario.duration:", "(0,");
    expect_error("[body]\nshape = cube\n", "t.ini:2: body.shape:", "box cylinder shell sphere");
    expect_error("[body]\nthis line has no equals sign\n", "t.ini:2:", "syntax");
    expect_error("mass = 1\n", "t.ini:1:", "outside any [section]");
    expect_error("[wheel.2]\nmass = 1\n", "t.ini: wheel.1:", "missing");
    expect_error("[wheel.1]\naxis = 0 0 0\n", "t.ini:2: wheel.1.axis:", "non-zero");
    expect_error("[wheel.1]\naxial_inertia = 1\ntransverse_inertia = 0.1\n",
                 "t.ini:2: wheel.1.axial_inertia:", "cannot exist");
    expect_error("[control]\nlaw = lyapunov\n", "t.ini:2: control.law:", "span");
    expect_error("[orbit]\neccentricity = 1.2\n", "t.ini:2: orbit.eccentricity:", "[0, 1)");
    expect_error("[integrator]\nmethod = rk4\n", "t.ini: integrator.step:", "fixed step");
    expect_error("[integrator]\nrtol = 0\n", "t.ini:2: integrator.rtol:", "(0, 1)");
    expect_error("[view]\nshow_h = maybe\n", "t.ini:2: view.show_h:", "true or false");
    expect_error("[damper]\ninertia = -0.2\n", "t.ini:2: damper.inertia:", "positive");
    expect_error("[damper]\ndamping = -1\n", "t.ini:2: damper.damping:", ">= 0");
    expect_error("[orbit]\nmu = 0\n", "t.ini:2: orbit.mu:", "positive");
    expect_error("[orbit]\naltitude = -7e6\n", "t.ini:2: orbit.altitude:", "1 km");
    expect_error("[orbit]\nradius = 10\n", "t.ini:2: orbit.radius:", "1 km");
    expect_error("[orbit]\ngravity_gradient = sometimes\n", "t.ini:2: orbit.gravity_gradient:", "true or false");
    expect_error(
        "[wheel.1]\naxis = 1 0 0\n[wheel.2]\naxis = 0 1 0\n[wheel.3]\naxis = 1 1 0\n[control]\nlaw = lyapunov\n",
        "t.ini:8: control.law:", "span");
    expect_error(
        "[wheel.1]\naxis = 1 0 0\n[wheel.2]\naxis = 0 1 0\n[wheel.3]\naxis = 0 0 1\n[control]\nlaw = lyapunov\nk_omega = 0\n",
        "t.ini:9: control.k_omega:", "positive");
    expect_error("[control]\nlaw = pid\n", "t.ini:2: control.law:", "none lyapunov");
    expect_error("[control]\ntarget = 0 0 0 0\n", "t.ini:2: control.target:", "zero quaternion");
    expect_error("[wheel.1]\nfriction = -0.1\n", "t.ini:2: wheel.1.friction:", ">= 0");
    expect_error("[wheel.1]\nspeed_rpm = 1e9\n", "t.ini:2: wheel.1.speed_rpm:", "below");
    expect_error("[wheel.1]\nstatic_imbalance = -1e-7\n", "t.ini:2: wheel.1.static_imbalance:", ">= 0");
    expect_error("[wheel.17]\nmass = 1\n", "t.ini:1: [wheel.17]:", "at most 16");
    expect_error("[wheel.x]\nmass = 1\n", "t.ini:1: [wheel.x]:", "unknown section");
    expect_error("[integrator]\nmethod = euler\n", "t.ini:2: integrator.method:", "rk4 dopri5 dop853");
    expect_error("[integrator]\natol = -1\n", "t.ini:2: integrator.atol:", "positive");
    expect_error("[view]\ntime_scale = -1\n", "t.ini:2: view.time_scale:", "[0, 1e7]");
    static char long_line[20000];
    memset(long_line, '9', sizeof long_line - 1);
    memcpy(long_line, "[body]\nmass = ", 14);
    expect_error(long_line, "t.ini:2:", "line longer than 8190 characters");
}

/* What libinih lets through by itself, pinned: text after a section's ']' is an error (inih
 * drops it), an empty value is a bad value of that key, a repeated key is refused naming both
 * lines (inih would take the last), indented key lines are ordinary keys, "[ body ]" is [body],
 * and CRLF with a BOM reads like LF. */
static void test_inih_quirks(void)
{
    expect_error("[body] mass = 3\n", "t.ini:1: [body]:", "text after ']'");
    expect_error("[scenario]\n\n[body]x\nmass = 3\n", "t.ini:3: [body]:", "text after ']'");
    expect_error("[body]\nmass =\n", "t.ini:2: body.mass:", "expected a number");
    expect_error("[body]\nmass = 1\nmass = -1\n", "t.ini:3: body.mass:", "given twice (first at line 2)");
    nt_error err = { 0 };
    ENSURE_OK(parse("[body]   # the hull\nmass = 2\n  length = 3\n\tsize = 1 2 3\n", &err), &err);
    ENSURE_NEAR(sc.physics.body.length, 3.0, 0.0);
    ENSURE(nt_scenario_key_line(&sc, "body.length") == 3);
    ENSURE_NEAR(sc.physics.body.size.z, 3.0, 0.0);
    ENSURE_OK(parse("\xEF\xBB\xBF[body]\r\nmass = 5\r\n[damper] ; on\r\n", &err), &err);
    ENSURE_NEAR(sc.physics.body.mass, 5.0, 0.0);
    ENSURE(sc.physics.damper.enabled);
    ENSURE_OK(parse("[ body ]\nmass = 6\n", &err), &err); /* spaces inside the brackets */
    ENSURE_NEAR(sc.physics.body.mass, 6.0, 0.0);
}

static void test_every_preset_is_valid(void)
{
    int n = nt_preset_count();
    ENSURE(n >= 7);
    for (int i = 0; i < n; i++) {
        const nt_preset *p = nt_preset_get(i);
        nt_error err = { 0 };
        ENSURE_OK(nt_scenario_load(&sc, p->name, &err), &err);
        ENSURE_OK(nt_scenario_validate(&sc, &err), &err);
        ENSURE_MSG(p->description[0] != 0, "preset %s has no description", p->name);
        ENSURE_MSG(sc.title[0] != 0, "preset %s has no title", p->name);
    }
    ENSURE(nt_preset_find("retrograde") && nt_preset_find("direct") && nt_preset_find("direct-vs-retrograde"));
    nt_error err = { 0 };
    ENSURE_OK(nt_scenario_load(&sc, "direct-vs-retrograde", &err), &err);
    ENSURE(sc.pane_count == 2);
    ENSURE(nt_scenario_load(&sc, "no-such-preset", &err) == NT_ERR_INPUT);
    ENSURE(strstr(err.message, "no such scenario") != NULL);
}

int main(void)
{
    RUN(test_parses_interface_example_with_units);
    RUN(test_inertia_products_sign_convention);
    RUN(test_euler_attitude_any_key_order);
    RUN(test_sections_switch_models_on);
    RUN(test_set_overrides_like_the_file);
    RUN(test_bad_inputs_name_file_line_key);
    RUN(test_inih_quirks);
    RUN(test_every_preset_is_valid);
    return nt_test_finish();
}
