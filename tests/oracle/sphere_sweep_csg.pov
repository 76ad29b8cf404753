// Tests: [CSG] sphere_sweep's inside test and its crossings in CSG: a linear sweep cut by a box
// (difference), a cubic sweep intersected with a sphere, a glass b_spline sweep (refraction through
// its interior, shadows through it), and a box minus a sweep (the sweep's inside, inverse).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -8.3> look_at <0.07, 0.41, 0> angle 50 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
difference {
  sphere_sweep { linear_spline 4, <-3.6, -1, 0.2>, 0.5, <-2.4, 1.2, 0.6>, 0.4, <-1.5, 0.1, 0.1>, 0.6, <-0.9, 1.4, 0.3>, 0.3 }
  box { <-4.01, 0.31, -1.03>, <-1.93, 2.07, 0.27> }
  pigment { rgb <1, 0.4, 0.2> }
}
intersection {
  sphere_sweep { cubic_spline 5, <0, -2, 0>, 0.2, <0.2, -1, 0.3>, 0.5, <0.9, 0.6, 0.1>, 0.7, <1.3, 1.6, 0.5>, 0.3, <2, 2, 1>, 0.2 }
  sphere { <0.7, 0.3, 0.2>, 0.93 }
  pigment { rgb <0.3, 0.6, 1> }
}
sphere_sweep { b_spline 5, <1.5, -1.2, -1.5>, 0.4, <2.2, -0.4, -1.7>, 0.6, <3.2, 0.5, -1.0>, 0.5, <3.5, 1.5, 0.4>, 0.3, <3.0, 2.4, 0.6>, 0.2
  pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { reflection 0.05 specular 0.5 }
  interior { ior 1.4 }
}
difference {
  box { <-1.93, -1.5, -2.87>, <0.41, -0.23, -1.39> }
  sphere_sweep { linear_spline 3, <-2.2, -0.4, -2.1>, 0.35, <-0.8, -0.2, -1.9>, 0.5, <0.7, -0.5, -2.3>, 0.3 }
  pigment { rgb <0.95, 0.85, 0.3> }
}
