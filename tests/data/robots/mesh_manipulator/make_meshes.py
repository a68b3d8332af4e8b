#!/usr/bin/env python3
"""Writes the test robot's meshes: boxes in STL, OBJ and COLLADA (run from this folder)."""


def box(low, high):
    (x0, y0, z0), (x1, y1, z1) = low, high
    v = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    # Outward-facing quads as vertex indices into v (bit 2: x, bit 1: y, bit 0: z).
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return v, [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]


def stl(path, low, high):
    v, tris = box(low, high)
    with open(path, "w") as out:
        out.write("solid box\n")
        for t in tris:
            out.write(" facet normal 0 0 0\n  outer loop\n")
            for i in t:
                out.write("   vertex %g %g %g\n" % v[i])
            out.write("  endloop\n endfacet\n")
        out.write("endsolid box\n")


def obj(path, low, high):
    v, tris = box(low, high)
    with open(path, "w") as out:
        out.write("# a box\n")
        for p in v:
            out.write("v %g %g %g\n" % p)
        for t in tris:
            out.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def dae(path, low, high, unit):
    v, tris = box(low, high)
    positions = " ".join("%g %g %g" % p for p in v)
    indices = " ".join("%d" % i for t in tris for i in t)
    with open(path, "w") as out:
        out.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="custom" meter="{unit}"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-positions">
          <float_array id="box-positions-array" count="{3 * len(v)}">{positions}</float_array>
          <technique_common>
            <accessor source="#box-positions-array" count="{len(v)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vertices"><input semantic="POSITION" source="#box-positions"/></vertices>
        <triangles count="{len(tris)}">
          <input semantic="VERTEX" source="#box-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="box-node" name="box"><instance_geometry url="#box"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


# The torso as the shipped robot's box, its file's origin at the torso's foot (z 0 to 0.95).
stl("meshes/torso.stl", (-0.125, -0.2, 0.0), (0.125, 0.2, 0.95))
# The forearms ten times too large, scaled by 0.1 in the URDF.
obj("meshes/forearm.obj", (-0.4, -0.4, -1.4), (0.4, 0.4, 1.4))
# The head in centimetres (COLLADA's unit), a y-up file read z-up as ROS does.
dae("meshes/head.dae", (-12, -12, -12), (12, 12, 12), 0.01)
