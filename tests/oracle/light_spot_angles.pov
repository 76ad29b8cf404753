// Tests: spotlight angles outside 0..90: a negative radius (cosine falloff, as radiosity/cornell.pov lights its box), a radius past 90 degrees, a falloff smaller than the radius, and an area spotlight with fade_distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7.3, -6.1> look_at <0, 0, 0.4> }
light_source { <-2.1, 3.1, -0.4> rgb 0.8 spotlight point_at <-2.2, 0, 0.3> radius -90 falloff 90 tightness 1 }
light_source { <2.3, 2.2, 1.1> rgb <0.5, 0.6, 1> spotlight point_at <2.0, 0, 0.9> radius 120 falloff 150 tightness 2 }
light_source { <0.3, 4.1, 2.7> rgb <1, 0.8, 0.5> spotlight point_at <0.1, 0, 2.4> radius 25 falloff 10 }
light_source { <0.2, 3.3, -1.9> rgb <1, 0.67, 0.21> * 3
  area_light 1.3 * x, 1.1 * z, 4, 4 adaptive 0
  spotlight radius -90 falloff 90 tightness 1 point_at <0.2, 0, -1.9>
  fade_power 2 fade_distance 1.2 }
sphere { <-1.1, 0.6, 0.3>, 0.6 pigment { rgb <0.9, 0.3, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }
