// Tests: media method 2 with samples 16, 64 and the confidence test: the extra samples past the minimum fall at random points in both renderers (POV-Ray draws them from its own generator), so the picture matches to ~50 dB with ~0.8% of pixels over 2%, and the bar is set at 45 dB / 2%.
// snell-test: --psnr 45 --max-off 2
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> right x*4/3 }
light_source { <4, 8, -5> rgb 1 }
light_source { <-2, 5, 1> rgb <1, 0.8, 0.6> spotlight point_at <0, 0, 0> radius 10 falloff 20 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <0, 1, 0>, 1.2 pigment { rgbt 1 } hollow
  interior { media { samples 16, 64 confidence 0.9 variance 0.001 method 2 jitter 0 scattering { 2, <0.4, 0.5, 0.6> } absorption 0.1
    density { spherical color_map { [0 rgb 0] [1 rgb 1] } scale 1.2 translate <0, 1, 0> } } } }
