// Tests: a light with media_attenuation on is dimmed by the fog along its shadow rays, which add none of the fog's colour (POV-Ray's ComputeFog on a shadow ray); a light without it is not dimmed (interior/media/hollow1.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 20, -100> look_at <0, 5, 0> }
fog { color rgb 0.5 distance 80 }
plane { y, -10 pigment { checker rgb <1, 1, 0> rgb <0, 1, 0> scale 20 } finish { ambient 0.2 diffuse 0.8 } hollow }
sphere { <-26, 20, 0>, 25 pigment { rgbt <1, 1, 1, 0.8> } finish { ambient 0 diffuse 0 phong 1 } interior { ior 1.05 } hollow }
light_source { <500, 600, -200>, rgb 40000 media_attenuation on }
light_source { <-50, 30, -60>, rgb <0.2, 0.1, 0.3> }
