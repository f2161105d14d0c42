# Which assignment `shadergrade check` grades this repository against.
assignment: course2015-gouraud
