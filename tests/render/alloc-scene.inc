// Included by alloc-scene.pov, so that opening a second file is swept too.
#macro Ring(R, N)
union {
	#for (I, 0, N - 1)
		sphere { <R * cos(2 * pi * I / N), 0.2, R * sin(2 * pi * I / N)>, 0.15 }
	#end
}
#end
