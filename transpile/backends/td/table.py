"""Names a TouchDesigner port cannot give a plate's own things. TouchDesigner compiles
GLSL 4.60 for Vulkan (targets.md), whose words are not GLSL ES 3.00's: a plate's name
that is one gets a trailing underscore in the TD port (passes/rename.py). Words that
GLSL ES 3.00 itself keeps (its §3.6: `filter`, `sample`, `dvec2`, `image2D`...) never
reach a port: the front end refuses them. Each keyword below is held by a test to glslang: valid as a
name in `#version 300 es`, refused in `#version 460` with -V (tests/test_frontend.py)."""
from __future__ import annotations

NAME = "TouchDesigner"

# GLSL 4.60 (Kessenich et al., rev. 8) §3.6 Keywords: keywords of 4.60 that ES 3.00
# neither has nor reserves
GLSL460_KEYWORDS = set("""
precise buffer
imageCubeArray iimageCubeArray uimageCubeArray image2DMS iimage2DMS uimage2DMS
image2DMSArray iimage2DMSArray uimage2DMSArray
""".split())
# GL_KHR_vulkan_glsl (which TouchDesigner's Vulkan compile takes, -V): its texture,
# sampler and subpass types are keywords
VULKAN_KEYWORDS = set("""
sampler samplerShadow
texture1D texture1DArray texture2D texture2DArray texture2DRect texture2DMS
texture2DMSArray texture3D textureCube textureCubeArray textureBuffer
itexture1D itexture1DArray itexture2D itexture2DArray itexture2DRect itexture2DMS
itexture2DMSArray itexture3D itextureCube itextureCubeArray itextureBuffer
utexture1D utexture1DArray utexture2D utexture2DArray utexture2DRect utexture2DMS
utexture2DMSArray utexture3D utextureCube utextureCubeArray utextureBuffer
subpassInput subpassInputMS isubpassInput isubpassInputMS usubpassInput usubpassInputMS
""".split())
# GLSL 4.60 §8: built-in functions ES 3.00 lacks. A plate's function of one of these
# names and a signature 4.60 has is a redefinition there (glslang: dFdxFine(float));
# a variable of such a name hides the builtin. Renamed either way.
GLSL460_BUILTINS = set("""
fma frexp ldexp bitCount bitfieldExtract bitfieldInsert bitfieldReverse findLSB findMSB
uaddCarry usubBorrow umulExtended imulExtended packUnorm4x8 packSnorm4x8 unpackUnorm4x8
unpackSnorm4x8 packDouble2x32 unpackDouble2x32 interpolateAtCentroid interpolateAtSample
interpolateAtOffset dFdxFine dFdyFine dFdxCoarse dFdyCoarse fwidthFine fwidthCoarse
textureQueryLod textureQueryLevels textureSamples textureGather textureGatherOffset
textureGatherOffsets imageLoad imageStore imageSize imageSamples imageAtomicAdd
atomicAdd atomicMin atomicMax atomicAnd atomicOr atomicXor atomicExchange atomicCompSwap
atomicCounter atomicCounterIncrement atomicCounterDecrement barrier memoryBarrier
groupMemoryBarrier subpassLoad anyInvocation allInvocations allInvocationsEqual
noise1 noise2 noise3 noise4 EmitVertex EndPrimitive
""".split())
# What the TD port declares itself, or TouchDesigner declares before it (D:
# docs.derivative.ca/Write_a_GLSL_TOP; this folder's DECLARED and TABLE["entry"])
# (fragColor is the kit's main()'s too, so a plate declares it at file scope never; a
# parameter of that name, as an imported mainImage's, only shadows it and stays)
TD_NAMES = {"vUV", "sTD2DInputs", "uTDOutputInfo", "TDTexInfo", "TDOutputSwizzle",
            "TD_NUM_2D_INPUTS"}
# TouchDesigner's own functions, uniforms and samplers begin so (TDDither, uTDMats,
# sTDNoiseMap, mTD...; D, "TouchDesigner specific Uniforms/Functions"): a plate's
# name there is moved out (`plate_TDx`) rather than risk one of them
TD_PREFIXES = ("TD", "uTD", "sTD", "mTD")

RESERVED = GLSL460_KEYWORDS | VULKAN_KEYWORDS | GLSL460_BUILTINS | TD_NAMES
