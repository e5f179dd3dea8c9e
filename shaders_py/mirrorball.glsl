// A mirror ball seen from infinity: the GLSL original of mirrorball.py.
// Stages: VERTEX_BALL / FRAGMENT_BALL; effect: EFFECT_REFLECT.

uniform samplerCube environment;
uniform float size;

#ifdef VERTEX_BALL
in vec2 a_ndc;
void main() { gl_Position = vec4(a_ndc, 0.0, 1.0); }
#endif

#ifdef FRAGMENT_BALL
out vec4 fColor;
void main() {
    vec2 ab = 2.0 * gl_FragCoord.xy / size - 1.0;
    float q = dot(ab, ab);
    vec3 n = vec3(ab, sqrt(max(1.0 - q, 0.0)));
    vec3 colour = vec3(0.0);
#ifdef EFFECT_REFLECT
    // texture()'s LOD from the whole quad, taken before the branch that leaves the ball
    vec3 r = reflect(vec3(0.0, 0.0, -1.0), n);
    vec3 dx = dFdx(r), dy = dFdy(r);
    if (q <= 1.0) colour = textureGrad(environment, r, dx, dy).rgb;
#endif
    fColor = vec4(colour, 1.0);
}
#endif
