// Tests: shadowless lights light no media (POV-Ray's fill light is not one of the light types its media sampling lights with), a light group's shadowless light neither, while the ordinary light does; the surfaces are lit by all of them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
light_source { <0, 100, 0> rgb 2 }
light_source { <-30, 10, -30> rgb <0.5, 0.5, 2> shadowless }
light_group {
  sphere { <-0.8, 0, 0>, 0.6 pigment { rgb 1 } }
  light_source { <-10, 0, -10> rgb <2, -1, -1> shadowless }
  global_lights on
}
sphere { <0.8, 0, 0>, 0.6 pigment { rgb 1 } }
sphere { 0, 1 scale 50 hollow
  texture { pigment { rgbt 1 } finish { ambient 0 diffuse 0 } }
  interior { media { scattering { 1, 0.05 } intervals 1 method 3 } }
}
