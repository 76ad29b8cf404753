// Tests: finish terms combined: ambient, diffuse, brilliance, phong, specular in one finish.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.1, -6.3> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgb <0.9, 0.4, 0.2> } finish { ambient 0.15 diffuse 0.7 brilliance 1.5 phong 0.5 phong_size 25 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.8, 0.3> } finish { ambient 0.05 diffuse 0.5 specular 0.6 roughness 0.03 } }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgb <0.3, 0.4, 0.9> } finish { ambient rgb <0.1, 0, 0.2> diffuse 0.9 brilliance 0.7 phong 0.4 specular 0.4 } }
plane { y, 0 pigment { rgb 0.7 } }
