// Mirror balls or a torus in a room: the GLSL original of mirrors.py (same algorithm, same names).
// Stages: VERTEX_MIRRORS / FRAGMENT_MIRRORS; effects: EFFECT_ROOM, EFFECT_MIRROR,
// EFFECT_PARALLAX, EFFECT_TRACE.

uniform vec3 eye;
uniform mat4 world_from_clip;
uniform vec3 centres[3];
uniform float radii[3];
uniform float hidden[3];
uniform float room_half;
uniform int max_bounces;
uniform float torus;
uniform float torus_major;
uniform float torus_minor;
uniform samplerCube cube0;
uniform samplerCube cube1;
uniform samplerCube cube2;

#ifdef VERTEX_MIRRORS
in vec2 a_ndc;
out vec3 v_dir;
void main() {
    vec4 world = world_from_clip * vec4(a_ndc, 1.0, 1.0);
    v_dir = world.xyz / world.w - eye;
    gl_Position = vec4(a_ndc, 0.0, 1.0);
}
#endif

#ifdef FRAGMENT_MIRRORS
in vec3 v_dir;
out vec4 fColor;
const float NO_HIT = 1e30;
const int MARCH_STEPS = 96;

vec3 wall_hit(vec3 origin, vec3 d) {
    vec3 t = (sign(d) * room_half - origin) / d;
    t = vec3(d.x == 0.0 ? NO_HIT : t.x, d.y == 0.0 ? NO_HIT : t.y, d.z == 0.0 ? NO_HIT : t.z);
    return origin + d * min(min(t.x, t.y), t.z);
}

vec3 wall_colour(vec3 p) {
    vec3 a = abs(p) / room_half;
    bool on_x = a.x >= a.y && a.x >= a.z;
    bool on_y = !on_x && a.y >= a.z;
    bool positive = (on_x ? p.x : (on_y ? p.y : p.z)) > 0.0;
    vec3 tint = on_x ? (positive ? vec3(0.85, 0.30, 0.25) : vec3(0.25, 0.55, 0.85))
              : on_y ? (positive ? vec3(0.95, 0.95, 0.90) : vec3(0.45, 0.42, 0.38))
                     : (positive ? vec3(0.30, 0.75, 0.35) : vec3(0.90, 0.75, 0.25));
    vec3 cells = floor(2.0 * p);
    float across = on_x ? cells.x : (on_y ? cells.y : cells.z);
    float checker = mod(cells.x + cells.y + cells.z - across, 2.0);
    float lamp = (on_y && positive && length(p.xz) < 0.6 * room_half) ? 1.0 : 0.0;
    return tint * (0.55 + 0.45 * checker) + lamp * vec3(1.5, 1.4, 1.2);
}

// nearest ball along origin + t d, t > 1e-4; index -1 for none
float ball_hit(vec3 origin, vec3 d, out int index) {
    float best = NO_HIT;
    index = -1;
    for (int i = 0; i < 3; ++i) {
        if (hidden[i] > 0.5) continue;
        vec3 oc = origin - centres[i];
        float b = dot(oc, d);
        float disc = b * b - (dot(oc, oc) - radii[i] * radii[i]);
        float t = -b - sqrt(max(disc, 0.0));
        if (disc >= 0.0 && t > 1e-4 && t < best) { best = t; index = i; }
    }
    return best;
}

float torus_distance(vec3 p) {
    vec3 q = p - centres[0];
    float ring = length(vec2(q.x, q.z)) - torus_major;
    return length(vec2(ring, q.y)) - torus_minor;
}

vec3 torus_normal(vec3 p) {
    vec3 q = p - centres[0];
    vec3 around = torus_major * normalize(vec3(q.x, 0.0, q.z));
    return normalize(q - around);
}

float torus_hit(vec3 origin, vec3 d, out int index) {
    float t = 2e-3;
    for (int k = 0; k < MARCH_STEPS; ++k) t = min(t + torus_distance(origin + d * t), 20.0);
    bool hit = abs(torus_distance(origin + d * t)) < 1e-3 && t < 20.0;
    index = hit ? 0 : -1;
    return hit ? t : NO_HIT;
}

float object_hit(vec3 origin, vec3 d, out int index) {
    if (torus > 0.5) {
        if (hidden[0] > 0.5) { index = -1; return NO_HIT; }
        return torus_hit(origin, d, index);
    }
    return ball_hit(origin, d, index);
}

vec3 object_normal(vec3 p, int index) {
    return torus > 0.5 ? torus_normal(p) : normalize(p - centres[max(index, 0)]);
}

void main() {
    vec3 d = normalize(v_dir);
    int index;
    float t = object_hit(eye, d, index);
    bool on_ball = index >= 0;
    vec3 colour = vec3(0.0);
#ifdef EFFECT_ROOM
    if (!on_ball) colour = wall_colour(wall_hit(eye, d));
#endif
    vec3 p = eye + d * (on_ball ? t : 0.0);
    vec3 r = reflect(d, object_normal(p, index));
#if defined(EFFECT_TRACE)
    bool live = on_ball;
    for (int k = 0; k < max_bounces; ++k) {
        int index2;
        float t2 = object_hit(p, r, index2);
        bool bounced = live && index2 >= 0;
        if (bounced) {
            p = p + r * t2;
            r = reflect(r, object_normal(p, index2));
        }
        live = bounced;
    }
    int last;
    object_hit(p, r, last);
    if (on_ball) colour = (live && last >= 0) ? vec3(0.0) : wall_colour(wall_hit(p, r));
#elif defined(EFFECT_MIRROR)
#ifdef EFFECT_PARALLAX
    vec3 lookup = wall_hit(p, r) - centres[max(index, 0)];
#else
    vec3 lookup = r;
#endif
    vec3 dx = dFdx(lookup), dy = dFdy(lookup);
    if (index == 0 && hidden[0] < 0.5) colour = textureGrad(cube0, lookup, dx, dy).rgb;
    if (index == 1 && hidden[1] < 0.5) colour = textureGrad(cube1, lookup, dx, dy).rgb;
    if (index == 2 && hidden[2] < 0.5) colour = textureGrad(cube2, lookup, dx, dy).rgb;
#endif
    fColor = vec4(colour, 1.0);
}
#endif
