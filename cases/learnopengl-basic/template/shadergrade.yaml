# Which assignment `shadergrade check` grades this repository against.
assignment: learnopengl-basic
