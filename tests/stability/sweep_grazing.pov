// Sphere sweeps at grazing and tangent contacts (an oracle scene: POV-Ray is right here): a sweep
// lying on the floor along its length (tangent to it everywhere), one crossing itself, two sweeps
// touching end to end, and a mirror sweep seen almost edge-on, with shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0.4, 0.9, -6.1> look_at <0.2, 0.35, 0> angle 50 }
light_source { <-4.3, 7.1, -5.2> rgb 1 }
light_source { <5.9, 2.7, -3.3> rgb <0.6, 0.55, 0.4> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.45 scale 0.5 translate <0.1, 0, 0.1> } }
sphere_sweep { linear_spline 3, <-3.1, 0.3, -0.2>, 0.3, <-1.1, 0.3, 0.6>, 0.3, <0.1, 0.3, -0.9>, 0.3
  pigment { rgb <0.95, 0.6, 0.25> } }
sphere_sweep { cubic_spline 6, <0.2, 0.3, 1.5>, 0.2, <0.5, 0.3, 0.8>, 0.2, <1.6, 0.9, 0.5>, 0.25,
  <1.0, 1.1, 1.4>, 0.2, <1.3, 0.2, 0.6>, 0.2, <2.0, 0.3, 0.2>, 0.2
  pigment { rgb <0.3, 0.9, 0.4> } finish { specular 0.5 } }
sphere_sweep { linear_spline 2, <1.8, 0.25, -1.2>, 0.25, <2.6, 0.45, -0.8>, 0.2 pigment { rgb <0.4, 0.5, 1> } }
sphere_sweep { linear_spline 2, <3.0, 0.65, -0.4>, 0.25, <2.6, 0.45, -0.8>, 0.2 pigment { rgb <1, 0.4, 0.5> } }
sphere_sweep { b_spline 5, <-2.5, 1.5, 2.6>, 0.2, <-1.5, 1.6, 2.7>, 0.3, <-0.5, 1.4, 2.6>, 0.3,
  <0.5, 1.7, 2.8>, 0.3, <1.5, 1.5, 2.6>, 0.2
  pigment { rgb 0.1 } finish { reflection 0.8 } rotate -84 * x translate <0, 3.0, 2.5> }
