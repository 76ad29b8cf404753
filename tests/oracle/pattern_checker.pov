// Tests: checker pattern with default colours (blue/green), explicit colours and a scaled 3-D checker on a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -6.6> look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.2, 1, 0>, 1 pigment { checker scale 0.41 translate <0.03, 0.07, 0.11> } }
sphere { < 1.2, 1, 0>, 1 pigment { checker color rgb <0.9, 0.9, 0.3> color rgb <0.6, 0.1, 0.1> scale <0.5, 0.3, 0.6> translate 0.013 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.25 scale 1.13 translate <0.31, 0, 0.17> } }
