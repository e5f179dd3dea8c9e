// Snell's window: the GLSL original of snell.py (same algorithm, same names).
// Stages: VERTEX_SNELL / FRAGMENT_SNELL; effects: EFFECT_WINDOW, EFFECT_REFLECTION,
// EFFECT_FRESNEL, EFFECT_DISPERSION.

uniform samplerCube environment;
uniform vec3 eye;
uniform mat4 world_from_clip;
uniform float depth;
uniform float eta;
uniform vec3 eta_rgb;
uniform float floor_depth;
uniform float visibility;
uniform vec3 water_colour;

#ifdef VERTEX_SNELL
in vec2 a_ndc;
out vec3 v_dir;
void main() {
    vec4 world = world_from_clip * vec4(a_ndc, 1.0, 1.0);
    v_dir = world.xyz / world.w - eye;
    gl_Position = vec4(a_ndc, 0.0, 1.0);
}
#endif

#ifdef FRAGMENT_SNELL
in vec3 v_dir;
out vec4 fColor;

float fresnel_dielectric(float cos_i, float cos_t, float e) {
    float rs = (e * cos_i - cos_t) / (e * cos_i + cos_t);
    float rp = (e * cos_t - cos_i) / (e * cos_t + cos_i);
    return 0.5 * (rs * rs + rp * rp);
}

vec3 underwater(vec3 origin, vec3 r, float travelled) {
    float s = (-floor_depth - origin.y) / min(r.y, -1e-6);
    vec3 hit = origin + r * s;
    float checker = mod(floor(hit.x) + floor(hit.z), 2.0);
    vec3 sand = mix(vec3(0.55, 0.48, 0.32), vec3(0.80, 0.72, 0.50), checker);
    return mix(water_colour, sand, exp(-(travelled + s) / visibility));
}

void main() {
    vec3 i = normalize(v_dir);
    vec3 n = vec3(0.0, -1.0, 0.0);
    float to_surface = depth / max(i.y, 1e-6);
    vec3 surface = eye + i * to_surface;
    vec3 sky = vec3(0.0);
    vec3 reflectance = vec3(1.0);
#ifdef EFFECT_DISPERSION
    for (int c = 0; c < 3; ++c) {
        vec3 t = refract(i, n, eta_rgb[c]);
        if (t != vec3(0.0)) {
#ifdef EFFECT_WINDOW
            sky[c] = texture(environment, t)[c];
#endif
#ifdef EFFECT_FRESNEL
            reflectance[c] = fresnel_dielectric(-dot(i, n), t.y, eta_rgb[c]);
#else
            reflectance[c] = 0.0;
#endif
        }
    }
#else
    vec3 t = refract(i, n, eta);
    if (t != vec3(0.0)) {
#ifdef EFFECT_WINDOW
        sky = texture(environment, t).rgb;
#endif
#ifdef EFFECT_FRESNEL
        reflectance = vec3(fresnel_dielectric(-dot(i, n), t.y, eta));
#else
        reflectance = vec3(0.0);
#endif
    }
#endif
    vec3 mirror = vec3(0.0);
#ifdef EFFECT_REFLECTION
    mirror = underwater(surface, reflect(i, n), to_surface);
#endif
    vec3 transmitted = mix(water_colour, sky, exp(-to_surface / visibility));
    fColor = vec4(mix(transmitted, mirror, reflectance), 1.0);
}
#endif
