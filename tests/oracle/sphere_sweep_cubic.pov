// Tests: sphere_sweep with cubic_spline (Catmull-Rom through the inner spheres; the first and last
// only steer), radii varying along the curve, a tight loop, tolerance, and a copy transformed by a
// non-uniform scale and a rotation; shadows on the floor and on the sweep itself.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -8.3> look_at <0.07, 0.41, 0> angle 50 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
#declare S = sphere_sweep { cubic_spline 7,
  <-4.1, 0.1, 0>, 0.3, <-3.1, -1.0, 0.2>, 0.5, <-1.2, 1.1, 1.1>, 0.3, <0.1, 0.05, -0.9>, 0.6,
  <1.6, 1.5, 0.1>, 0.2, <3.1, 0.1, 0.9>, 0.45, <4.0, 1.0, 0.0>, 0.3
  tolerance 1e-4
}
object { S pigment { rgb <0.2, 0.5, 1> } finish { phong 0.6 phong_size 30 } }
sphere_sweep { cubic_spline 6, <0, 0, -1>, 0.1, <0, 0, 0>, 0.2, <1, 0.2, 0.6>, 0.25,
  <0.2, 0.5, 1.2>, 0.15, <-0.4, 0.4, 0.2>, 0.3, <0, 1.4, 0>, 0.1
  pigment { rgb <1, 0.75, 0.2> } finish { specular 0.6 }
  translate <-2.2, -1.2, -1.6>
}
object { S scale <0.4, 0.6, 0.5> rotate <0, 30, -15> translate <1.6, -1.0, -2.3>
  pigment { rgb <0.9, 0.3, 0.8> } }
