// Tests: isosurface hard cases: the camera inside the container (and over a wavy floor whose container it is in), a glass isosurface ball refracting (rays that start on and inside the surface), shadows cast from the surface onto itself.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0.2, 0.9, -2.3> look_at <0, 0.2, 0.5> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
isosurface {
  function { y - 0.12*sin(4.1*x)*cos(3.3*z) }
  contained_by { box { <-6, -1, -6>, <6, 1.5, 6> } }
  max_gradient 1.6
  pigment { checker rgb 0.9 rgb <0.3, 0.4, 0.6> scale 0.41 }
}
isosurface {
  function { sqrt(x*x + y*y + z*z) - 0.45 + 0.03*sin(13*x) }
  contained_by { sphere { 0, 0.6 } }
  max_gradient 1.5
  pigment { rgbf <0.95, 1, 0.95, 0.9> }
  finish { reflection 0.1 }
  interior { ior 1.4 }
  translate <-0.35, 0.62, 0.7>
}
isosurface {
  function { abs(x) + abs(y) + abs(z) - 0.35 }
  contained_by { box { -0.5, 0.5 } }
  pigment { rgb <0.9, 0.5, 0.2> }
  rotate <0, 21, 0> translate <0.62, 0.5, 0.4>
}
