"""The lecture's cube-map reflection and refraction shaders, as GLSL, on softgl.

    python examples/lecture_reflection_glsl.py

The lecture's fragment shader passes a ``vec4 dir`` to ``texture(uCubeTex, ...)``; GLSL's
samplerCube takes a vec3 direction, so softgl rejects it as a GLSL compiler does (the
message is printed), and the fixed line (``dir.xyz``) renders two spheres: a mirror and a
glass one (``refract`` returns exactly zero past the critical angle; the shader falls
back to the reflection there). Writes lecture_reflection.png.
"""
import numpy as np

import softgl as sg
from softgl.io import write_image
from softgl.scene import environments, mesh, transforms

VERTEX = """#version 330
uniform mat4 uModel;
uniform mat4 uClipFromWorld;
in vec3 aPosition;
in vec3 aNormal;
out vec3 vPosition;
out vec3 vNormal;
void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vPosition = world.xyz;
    vNormal = mat3(uModel) * aNormal;
    gl_Position = uClipFromWorld * world;
}
"""

FRAGMENT = """#version 330
uniform samplerCube uCubeTex;
uniform vec3 uEye;
uniform float uEta;          // 0: a mirror; else n1 / n2 for refraction
in vec3 vPosition;
in vec3 vNormal;
out vec4 fragColor;
void main() {
    vec3 I = normalize(vPosition - uEye);
    vec3 N = normalize(vNormal);
    vec4 dir = vec4(reflect(I, N), 0.0);
    if (uEta > 0.0) {
        vec3 T = refract(I, N, uEta);
        if (T != vec3(0.0))
            dir = vec4(T, 0.0);
    }
    fragColor = texture(uCubeTex, dir);
}
"""

try:
    sg.Program.from_glsl(VERTEX, FRAGMENT)
except sg.GLSLError as err:
    print(f"the lecture's line: {err}")
program = sg.Program.from_glsl(VERTEX, FRAGMENT.replace("texture(uCubeTex, dir)", "texture(uCubeTex, dir.xyz)"))

cube = sg.samplerCube(sg.TextureCube(environments.procedural_cube(256), mipmaps=True),
                      sg.Sampler(min_filter=sg.LINEAR_MIPMAP_LINEAR, mag_filter=sg.LINEAR))
eye = np.float32([0.0, 0.4, 4.0])
clip_from_world = transforms.clip_from_view(45.0, 4 / 3, 0.1, 50.0) @ transforms.view_from_world(eye, (0, 0, 0))
sphere = mesh.uv_sphere(0.9)
fb = sg.Framebuffer(640, 480)
fb.clear(color=(0.02, 0.02, 0.05, 1.0))
for x, eta in ((-1.0, 0.0), (1.0, 1.0 / 1.5)):
    sg.draw(fb, program, attributes={"aPosition": sphere.positions, "aNormal": sphere.normals},
            indices=sphere.indices, uniforms={"uModel": transforms.translation((x, 0, 0)),
                                              "uClipFromWorld": clip_from_world, "uCubeTex": cube,
                                              "uEye": eye, "uEta": eta}, cull_face="back")
write_image("lecture_reflection.png", fb.color)
print(f"lecture_reflection.png: {cube.lookups} cube-map lookups")
