// Tests: text with each font POV-Ray ships (timrom, cyrvetic named without its
// extension, crystal), kerned pairs (AV, To, Yo), a space, an offset vector
// that also moves glyphs up, and `internal` fonts 1 and 0 (the POV-Ray logo).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.9, 0.9, -5.3> look_at <1.9, 0.55, 0> angle 52 }
light_source { <-6.1, 9.3, -11.7> rgb 1 }
light_source { <4.3, 2.9, -8.9> rgb 0.45 }
plane { y, -0.61 pigment { checker rgb 0.85 rgb 0.4 scale 0.53 } }
text { ttf "timrom.ttf" "AVAST, Yo To" 0.15, 0
	pigment { rgb <1, 0.55, 0.2> } finish { phong 0.4 } translate <-0.3, 1.3, 0> }
text { ttf "cyrvetic" "Kerning: AWAY" 0.2, <0.02, 0.03, 0.5>
	pigment { rgb <0.3, 0.7, 1> } scale 0.8 translate <-0.4, 0.55, 0> }
text { ttf "crystal.ttf" "mono 42 {}" 0.1, 0
	pigment { rgb <0.4, 0.95, 0.45> } scale 0.55 translate <-0.1, 0.05, 0> }
text { internal 1 "Times" 0.1, 0 pigment { rgb 0.95 } scale 0.5 translate <-0.2, -0.45, 0> }
text { internal 0 "ab" 0.25, 0 pigment { rgb <1, 1, 0.2> } scale 0.7 translate <2.7, -0.5, -0.2> }
