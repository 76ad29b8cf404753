// Hard case: glass (ior 1.5) holding water (ior 1.33) holding an air bubble (ior 1.0): three nested
// interiors, so each ray needs the right from/to ratio at every surface.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 16 }
camera { location <0, 1.8, -4.5> look_at <0, 1.1, 0> angle 50 }
background { rgb <0.6, 0.7, 0.85> }
light_source { <-4, 8, -6> rgb 1 }
sphere { <0, 1.2, 0>, 1.1 pigment { rgbf <0.97, 1, 0.97, 0.95> } finish { ambient 0 diffuse 0 phong 0.5 } interior { ior 1.5 } }
sphere { <0, 1.2, 0>, 0.95 pigment { rgbf <0.8, 0.9, 1, 0.95> } finish { ambient 0 diffuse 0 } interior { ior 1.33 } }
sphere { <0.25, 1.4, -0.3>, 0.35 pigment { rgbf 1 } finish { ambient 0 diffuse 0 phong 0.4 } interior { ior 1.0 } }
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.2, 0.5> scale 0.4 } }
