// Radiosity: a closed room lit by one light, its walls, a sphere, a box and
// a column bleeding colour on each other (one bounce, rad_def.inc's
// Radiosity_Fast settings written out: count 80, error_bound 0.4,
// nearest_count 5). Stresses the sample cache (how often the final render
// finds a sample to reuse or gathers its own) and the sample rays.
// Render with both: povray +Ibench/scenes/radiosity.pov +W320 +H240 +A0.3
// -J +WT1 and snell with the same switches; POV-Ray's +WT1 picture is the
// comparison point (its pictures with more threads depend on the
// scheduling), and issue 23's bar is 30 dB from it.
#version 3.7;
global_settings {
  assumed_gamma 1.0
  radiosity {
    pretrace_start 0.08 pretrace_end 0.02
    count 80 nearest_count 5 error_bound 0.4
    recursion_limit 1 low_error_factor 0.9
  }
}
camera { location <0.2, 1.6, -4.1> look_at <0, 1, 0.5> angle 62 }
light_source { <1.1, 2.9, -1.2> rgb 1.1 }
#default { finish { ambient 0 diffuse 0.75 } }
plane { y, 0 pigment { checker rgb <0.8, 0.78, 0.74> rgb <0.62, 0.6, 0.58> scale 0.5 } }
plane { y, 3.2 pigment { rgb 0.85 } }
plane { z, 3 pigment { rgb <0.9, 0.35, 0.3> } }
plane { z, -4.5 pigment { rgb 0.7 } }
plane { x, -2.5 pigment { rgb <0.35, 0.85, 0.35> } }
plane { x, 2.5 pigment { rgb <0.3, 0.35, 0.9> } }
sphere { <0.3, 0.7, 0.6>, 0.7 pigment { rgb <1, 0.85, 0.5> } }
box { <-1.8, 0, 1.2>, <-0.8, 1.3, 2.2> rotate 20*y pigment { rgb 0.9 } }
cylinder { <1.6, 0, 1.8>, <1.6, 3.2, 1.8>, 0.3 pigment { rgb <0.95, 0.95, 0.9> } }
