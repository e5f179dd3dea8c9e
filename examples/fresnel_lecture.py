"""Fresnel as the lecture writes it, fr = offset + scale (1 + V.N)^n, beside Schlick and Fresnel's equations.

    python examples/fresnel_lecture.py

V is the unit view ray towards the surface, so 1 + V.N = 1 - cos(theta). Writes
fresnel_strip.png (a glass sphere, ior 1.5, for n in 0.5, 1, 2, 5, 10 across and scale
0.1, 0.5 down, offset 0; Schlick's approximation last in each row) and
fresnel_curves.png (reflectance against the angle of incidence), and prints the
curves at a few angles.
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shaders_py.snell import fresnel_dielectric  # noqa: E402
from softgl.io import write_image  # noqa: E402
from softgl.scene import envmap_scene  # noqa: E402

POWERS, SCALES, IOR, OFFSET, TILE = (0.5, 1.0, 2.0, 5.0, 10.0), (0.1, 0.5), 1.5, 0.0, 192


def lecture(cos_i, scale, power):
    return np.clip(OFFSET + scale * (1.0 - cos_i) ** power, 0.0, 1.0)


def schlick(cos_i):
    f0 = ((IOR - 1) / (IOR + 1)) ** 2
    return f0 + (1 - f0) * (1 - cos_i) ** 5


def exact(cos_i):
    """Air to glass: Fresnel's equations, unpolarised."""
    eta = 1.0 / IOR
    cos_t = np.sqrt(1.0 - eta * eta * (1.0 - cos_i * cos_i))
    return fresnel_dielectric(cos_i, cos_t, eta)


def render(**options):
    scene = envmap_scene.EnvmapScene(width=TILE, height=TILE, environment="sky", environment_size=256, ior=IOR,
                                     effects=("skybox", "refract", "fresnel"), fresnel_offset=OFFSET, **options)
    return envmap_scene.render(scene)[..., :3]


rows = []
for scale in SCALES:
    tiles = [render(fresnel_scale=scale, fresnel_power=power) for power in POWERS]
    rows.append(np.concatenate(tiles + [render(schlick=True)], axis=1))
write_image("fresnel_strip.png", np.concatenate(rows[::-1], axis=0))   # row 0 is the bottom: scale 0.1 on top
print("fresnel_strip.png: columns n = " + ", ".join(str(p) for p in POWERS) + ", Schlick; rows scale "
      + ", ".join(str(s) for s in SCALES))

theta = np.radians(np.linspace(0.0, 90.0, 181))
cos_i = np.cos(theta)
fig, ax = plt.subplots(figsize=(8, 5))
for scale, style in zip(SCALES, ("--", ":")):
    for power in POWERS:
        ax.plot(np.degrees(theta), lecture(cos_i, scale, power), style, label=f"scale {scale}, n {power}")
ax.plot(np.degrees(theta), schlick(cos_i), "k-", lw=2, label="Schlick (ior 1.5)")
ax.plot(np.degrees(theta), exact(cos_i), "r-", lw=2, label="Fresnel's equations (ior 1.5)")
ax.set(xlabel="angle of incidence (degrees)", ylabel="reflectance", xlim=(0, 90), ylim=(0, 1),
       title="fr = offset + scale (1 + V.N)^n against Schlick and the exact dielectric")
ax.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig("fresnel_curves.png", dpi=110)
print("fresnel_curves.png")

angles = (0, 30, 45, 60, 75, 85, 89)
print("reflectance at " + ", ".join(f"{a}" for a in angles) + " degrees:")
c = np.cos(np.radians(angles))
print(f"  {'exact':18s}" + "".join(f"{v:7.3f}" for v in exact(c)))
print(f"  {'Schlick':18s}" + "".join(f"{v:7.3f}" for v in schlick(c)))
for scale in SCALES:
    for power in POWERS:
        print(f"  {f'scale {scale} n {power}':18s}" + "".join(f"{v:7.3f}" for v in lecture(c, scale, power)))
