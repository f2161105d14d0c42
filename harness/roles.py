"""The roles of the contract (docs/contract.md): every value the harness provides, by canonical name.

Data only: the names real course code uses for each (aliases), the declared types adapted
without loss, and the lighting term each value feeds. contract.py binds a program by them.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Role:
    name: str  # canonical name, also what the reference shaders declare
    glsl_type: str  # canonical type
    meaning: str
    aliases: tuple[str, ...] = ()
    accepts: tuple[str, ...] = ()  # other declared types adapted without loss
    term: str | None = None  # the lighting term this value feeds: zeroed for term checks
    # a declared type that does not fit is a contract error only for a strict role under its own
    # name; a generic framework name (`scale`, `near`) of another type is simply not this role
    strict: bool = True


def _r(name: str, t: str, meaning: str, aliases: str = "", accepts: str = "", term: str | None = None,
       strict: bool = True) -> Role:
    return Role(name, t, meaning, tuple(aliases.split()), tuple(accepts.split()), term, strict)


ATTRIBUTES: tuple[Role, ...] = (
    _r("vPosition", "vec4", "vertex position in model space, w = 1",
       "position aPosition a_position vertexPosition inPosition in_position vertex vPos aPos pos", "vec3"),
    _r("vNormal", "vec3", "unit vertex normal in model space",
       "normal aNormal a_normal vertexNormal inNormal in_normal vNorm aNorm", "vec4"),
    _r("vTexCoord", "vec2", "texture coordinates of the mesh (u, v)",
       "texCoord texcoord vTexCoords texCoords aTexCoord aTexCoords a_texcoord inTexCoord in_texcoord vTex "
       "textureCoord textureCoords texCoordinate vUV aUV uv", "vec3 vec4"),
)

UNIFORMS: tuple[Role, ...] = (
    _r("modelMatrix", "mat4", "model -> world", "model modelMat model_matrix mModel mMatrix M uModelMatrix"),
    _r("viewMatrix", "mat4", "world -> eye (eye at the origin, looking down -z)",
       "view viewMat view_matrix camera cameraMatrix mView vMatrix V lookAt lookAtMatrix vMat"),
    _r("projMatrix", "mat4", "eye -> clip",
       "projectionMatrix projection proj projMat projection_matrix perspectiveMatrix perspective mProjection "
       "pMatrix P pMat"),
    _r("modelViewMatrix", "mat4", "viewMatrix * modelMatrix", "modelView mvMatrix MV model_view_matrix mv"),
    _r("mvpMatrix", "mat4", "projMatrix * viewMatrix * modelMatrix",
       "modelViewProjectionMatrix modelViewProjection MVP mvp_matrix"),
    _r("normalMatrix", "mat3", "inverse transpose of the upper 3x3 of viewMatrix * modelMatrix",
       "normalMat normal_matrix nMatrix", "mat4"),
    _r("lightPosition", "vec4", "light position in WORLD space (eye space where the assignment sends it so), w = 1",
       "lightPos lightSourcePosition light_position lightPosition_world lPosition light_pos lightLocation "
       "lightSourcePos ls_position", "vec3"),
    _r("lightColor", "vec4", "light colour I_d (also I_s unless a scene gives lightSpecular)",
       "lightSourceColor light_color lightColour lightIntensity lightDiffuse Id Il lightSourceColour lightCol "
       "source_light_col ls_color", "vec3", term="diffuse specular"),
    _r("lightSpecular", "vec4", "the light's specular colour I_s (the light colour unless a scene sets light.specular)",
       "specularLight light_specular lightSpecularColor lightSpecularColour specularLightColor lightSpec Ls",
       "vec3", term="specular"),
    _r("ambientLight", "vec4", "ambient light I_a",
       "ambientLightColor ambient_light ambientLightColour ambientIntensity Ia ambientLightIntensity ambiColor "
       "ambient_light_col light_ambient ls_ambient_color sceneAmbLightColor ambCol", "vec3", term="ambient"),
    _r("ambientColor", "vec4", "material ambient colour O_a",
       "ambient ambient_color ambientColour Oa m_ambient materialAmbient ambientMaterial arrayAmbient ambMatCol "
       "ambMatColor", "vec3", term="ambient"),
    _r("diffuseColor", "vec4", "material diffuse colour O_d",
       "diffuse diffuse_color diffuseColour Od m_diffuse materialDiffuse diffuseMaterial arrayDiffuseColor "
       "diffuseMatCol diffMatColor objectColor objectColour object_color objColor surfaceColor", "vec3",
       term="diffuse"),
    _r("specularColor", "vec4", "material specular colour O_s",
       "specColor specular specular_color specularColour specColour Os m_specular materialSpecular "
       "specularMaterial specMatCol specMatColor spec_color Is", "vec3", term="specular"),
    _r("shininess", "float", "specular exponent n",
       "specExp specularExponent specular_exponent sExponent exponent Ns shine specExponent materialShininess "
       "specPower specularPower spect specularE spec_exp n", "int", term="specular"),
    _r("ka", "float", "ambient reflection coefficient k_a",
       "ambientReflectionCoefficient ambient_reflection_coefficient ambientCoefficient ambientCoeff kAmbient "
       "ambRefCoef ambRefCoeff ambient_reflect_coef ambientref", "vec3 vec4", term="ambient"),
    _r("kd", "float", "diffuse reflection coefficient k_d",
       "diffuseReflectionCoefficient diffuse_reflection_coefficient diffuseCoefficient diffuseCoeff kDiffuse "
       "diffRefCoef diffRefCoeff diffuse_reflect_coef diffuseref", "vec3 vec4", term="diffuse"),
    _r("ks", "float", "specular reflection coefficient k_s",
       "specularReflectionCoefficient specular_reflection_coefficient specularCoefficient specularCoeff "
       "kSpecular specRefCoef specRefCoeff spec_reflect_coef specularref specularCoef", "vec3 vec4",
       term="specular"),
    # Angel and Shreiner's products, computed by the application: light x coefficient x material
    _r("ambientProduct", "vec4", "I_a k_a O_a (Angel's AmbientProduct)", "ambient_product ambientProd ambProduct",
       "vec3", term="ambient"),
    _r("diffuseProduct", "vec4", "I_d k_d O_d (Angel's DiffuseProduct)", "diffuse_product diffuseProd diffProduct",
       "vec3", term="diffuse"),
    _r("specularProduct", "vec4", "I_s k_s O_s (Angel's SpecularProduct)",
       "specular_product specularProd specProduct", "vec3", term="specular"),
    _r("kCoeff", "vec3", "(k_a, k_d, k_s) packed", "kCoeffs kCoefficients coefficients reflectionCoefficients",
       "vec4", term="ambient diffuse specular"),
    _r("attenuation", "vec3", "(constant, linear, quadratic) distance attenuation",
       "lightAttenuation attenuationCoefficients attenuationFactors"),
    # ... one number each, as LearnOpenGL's Light struct has them (light.constant, light.linear, ...)
    _r("attenuationConstant", "float", "the constant term of the attenuation", "lightConstant constantAttenuation"),
    _r("attenuationLinear", "float", "the linear term of the attenuation", "lightLinear linearAttenuation"),
    _r("attenuationQuadratic", "float", "the quadratic term of the attenuation",
       "lightQuadratic quadraticAttenuation"),
    # a light's direction and cone (directional and spot lights), and the light that lights no surface
    _r("lightDirection", "vec3", "where a directional light's rays go, or a spot light's axis (WORLD space, eye "
       "space where the assignment sends the light so)",
       "light_direction lightDirection_world spotDirection spotDir spot_direction lightSpotDirection "
       "lightAxis", "vec4"),
    _r("spotCutoff", "float", "cosine of a spot light's cut-off half-angle (LearnOpenGL's cutOff; -1: no spot)",
       "lightCutOff cutOff cut_off spotCosCutoff cosCutoff lightCosCutoff spotCutOff lightSpotCosCutoff "
       "lightInnerCutOff innerCutOff"),
    _r("spotOuterCutoff", "float", "cosine of where a spot light's soft edge reaches 0 (LearnOpenGL's outerCutOff)",
       "lightOuterCutOff outerCutOff outer_cut_off spotOuterCutOff spotCosOuterCutoff cosOuterCutoff"),
    _r("spotCutoffDegrees", "float", "a spot light's cut-off half-angle in degrees (OpenGL's spotCutoff; 180: no spot)",
       "lightSpotCutoff spotAngle spotCutoffAngle cutoffAngle lightCutoffAngle lightSpotAngle"),
    _r("spotExponent", "float", "a spot light's fall-off exponent (OpenGL's and Angel's; 0: none)",
       "lightSpotExponent spotExp spot_exponent lightSpotExp spotlightExponent lightExponent"),
    _r("globalAmbient", "vec4", "global ambient light I_ga, lit by no light (OpenGL's light model ambient)",
       "globalAmbientLight global_ambient sceneAmbient ambientGlobal lightModelAmbient worldAmbient",
       "vec3", term="ambient"),
    _r("cameraPosition", "vec4", "eye position in WORLD space, w = 1",
       "eyePosition cameraPos eyePos viewPosition viewPos camPos eye camera_position cPosition", "vec3"),
    # The course's later framework builds its matrices in the vertex shader from parameters
    # (student-patterns.md, "The course's frameworks"): the scene's transform and camera.
    _r("theta", "vec3", "rotation angles about x, y, z in degrees (the scene's rotate_deg)", strict=False),
    _r("trans", "vec3", "translation (the scene's translate)", strict=False),
    _r("scale", "vec3", "scale factors along x, y, z (the scene's scale)", strict=False),
    _r("cLookAt", "vec3", "the point the camera looks at, world space", "lookAtPoint cameraTarget", strict=False),
    _r("cUp", "vec3", "the camera's up vector, world space", "cameraUp upVector", strict=False),
    _r("left", "float", "view volume: left edge at the near plane (glFrustum)", strict=False),
    _r("right", "float", "view volume: right edge at the near plane", strict=False),
    _r("top", "float", "view volume: top edge at the near plane", strict=False),
    _r("bottom", "float", "view volume: bottom edge at the near plane", strict=False),
    _r("near", "float", "view volume: distance to the near plane", "zNear", strict=False),
    _r("far", "float", "view volume: distance to the far plane", "zFar", strict=False),
    # ... and its 2021 edition sends the pieces as matrices
    _r("translationMatrix", "mat4", "the model transform's translation", "tMat translateMatrix"),
    _r("rotationXMatrix", "mat4", "the model transform's rotation about x", "xMat rotateXMatrix"),
    _r("rotationYMatrix", "mat4", "the model transform's rotation about y", "yMat rotateYMatrix"),
    _r("rotationZMatrix", "mat4", "the model transform's rotation about z", "zMat rotateZMatrix"),
    _r("scaleMatrix", "mat4", "the model transform's scale", "sMat scaleMat"),
)

# roles the harness computes from others when it sends them (contract.adapt): what each is made of
DERIVED: dict[str, tuple[str, ...]] = {
    "ambientProduct": ("ambientLight", "ka", "ambientColor"),
    "diffuseProduct": ("lightColor", "kd", "diffuseColor"),
    "specularProduct": ("lightSpecular", "ks", "specularColor"),
    "kCoeff": ("ka", "kd", "ks"),
}

# what each light of a scene has its own of: light k's value of role r is r@k (k = 1, 2, ...; the
# first light's is r itself), and the j-th light of a kind's r@point0, r@directional1, ... (LearnOpenGL's
# `pointLights[j]`, `dirLight`, `spotLight`); a slot the scene has no light for reads as a light that is off
LIGHT_ROLES = frozenset((
    "lightPosition", "lightDirection", "lightColor", "lightSpecular", "ambientLight", "attenuation",
    "attenuationConstant", "attenuationLinear", "attenuationQuadratic", "spotCutoff", "spotOuterCutoff",
    "spotCutoffDegrees", "spotExponent", "ambientProduct", "diffuseProduct", "specularProduct"))
LIGHT_KINDS = ("point", "directional", "spot")


def slot_key(role: str, slot: str) -> str:
    """The key of one light's value of a role ("" and "0" are the first light)."""
    return role if slot in ("", "0") else f"{role}@{slot}"


def base_role(key: str) -> str:
    return key.split("@", 1)[0]


# a uniform struct's members (`material.diffuse`, `light.position`): a struct variable whose name
# holds one of these words is that group, and its members are looked up as group + member
STRUCT_GROUPS = (("light", "light"), ("lamp", "light"), ("mat", "material"))

SAMPLER_TYPES = ("sampler2D", "samplerCube")  # what the harness can bind a texture to
COMPONENTS = {
    "float": 1, "int": 1, "uint": 1, "bool": 1, "vec2": 2, "vec3": 3, "vec4": 4, "ivec2": 2, "ivec3": 3,
    "ivec4": 4, "uvec2": 2, "uvec3": 3, "uvec4": 4, "bvec2": 2, "bvec3": 3, "bvec4": 4, "mat2": 4, "mat3": 9,
    "mat4": 16,
}


def alias_table_markdown() -> str:
    """The table of docs/contract.md (a test keeps the two the same)."""
    rows = ["| role (canonical name) | type | also accepted types | meaning | aliases |",
            "| --- | --- | --- | --- | --- |"]
    for r in (*ATTRIBUTES, *UNIFORMS):
        aliases = ", ".join(f"`{a}`" for a in r.aliases) or "—"
        rows.append(f"| `{r.name}` | {r.glsl_type} | {', '.join(r.accepts) or '—'} | {r.meaning} | {aliases} |")
    return "\n".join(rows)


