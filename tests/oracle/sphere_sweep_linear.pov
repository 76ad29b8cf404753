// Tests: sphere_sweep with linear_spline: cone-like segments between spheres of different radii,
// a sharp bend, a segment much shorter than its radii, a straight run of equal radii, a shadow on
// the floor, and a second sweep rotated, scaled (uniformly and not) and moved.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -8.3> look_at <0.07, 0.41, 0> angle 50 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
sphere_sweep { linear_spline 6,
  <-3.1, -1.0, 0.2>, 0.5, <-1.2, 1.1, 1.1>, 0.3, <0.1, 0.05, -0.9>, 0.6,
  <0.35, 0.2, -0.8>, 0.7, <1.6, 1.5, 0.1>, 0.2, <3.1, 1.5, 0.9>, 0.2
  pigment { rgb <1, 0.4, 0.2> } finish { phong 0.6 phong_size 30 }
}
sphere_sweep { linear_spline, 4, <-1, 0, 0>, 0.15, <0, 0.7, 0>, 0.35, <1, 0, 0.2>, 0.1, <1.6, 0.9, 0.4>, 0.25
  pigment { rgb <0.3, 0.6, 1> } finish { specular 0.5 }
  scale <1.2, 0.9, 1.1> rotate <10, -25, 5> translate <-1.4, -0.9, -2.1>
}
sphere_sweep { linear_spline 3, <0, 0, 0>, 0.2, <0.8, 0.3, 0>, 0.3, <1.2, -0.4, 0.3>, 0.1
  pigment { rgb <0.4, 0.95, 0.45> }
  scale 1.3 rotate 35 * y translate <1.5, -1.0, -2.4>
}
