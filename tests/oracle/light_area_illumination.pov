// Tests: area_illumination: each area-light sample shades with its own direction and distance fade (a long light close to the floor), highlights per sample, a spot area light, and a wall lit from behind its light's centre as POV-Ray allows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5.6, -6.8> look_at <0, 0, 0.6> }
light_source { <0, 0.9, 0.7> rgb <1, 0.9, 0.7> * 1.4 area_light 5.1 * x, 0.3 * z, 9, 2 adaptive 1
  fade_distance 1.1 fade_power 2 area_illumination }
light_source { <1.9, 3.3, -1.2> rgb <0.5, 0.6, 1> area_light 1.2 * x, 1.2 * z, 3, 3
  spotlight point_at <1.6, 0, -0.9> radius 15 falloff 35 area_illumination on }
light_source { <-2.2, 2.1, 2.2> rgb 0.4 area_light 0.1 * x, 3.3 * z, 2, 5 area_illumination off }
sphere { <-1.1, 0.45, -0.8>, 0.45 pigment { rgb <0.9, 0.3, 0.3> } finish { phong 0.8 specular 0.3 } }
plane { y, 0 pigment { rgb 0.9 } }
box { <-3.5, 0, 2.9>, <3.5, 2.5, 3.1> pigment { rgb 0.8 } }
