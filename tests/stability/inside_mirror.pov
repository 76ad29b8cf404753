// Hard case: the camera inside a mirrored sphere with a light and a small ball inside too; every ray
// bounces until max_trace_level (here 20) or adc_bailout stops it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 }
camera { location <0.2, 0.1, -1.2> look_at <0, 0, 0> angle 80 }
light_source { <0.5, 1.2, -0.4> rgb 1 }
sphere { 0, 2 pigment { rgb <0.6, 0.7, 0.9> } finish { ambient 0.02 diffuse 0.2 reflection 0.8 } }
sphere { <0.3, -0.6, 0.4>, 0.45 pigment { rgb <0.9, 0.3, 0.1> } finish { phong 0.6 } }
