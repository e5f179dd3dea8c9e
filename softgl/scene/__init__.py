"""Scenes: meshes, cameras, transforms, scene files, and the shipped scenes (earth, envmap,
orbit, snell, mirrorball, room), each a Frame of passes that softgl or a real GL renders."""
