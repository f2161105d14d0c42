# Which assignment `shadergrade check` grades this repository against.
assignment: learnopengl-multiple-lights
