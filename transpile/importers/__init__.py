"""Shaders people bring from elsewhere, made plates through the same front end.

An importer parses the foreign shader with the plate parser, type-checks it against
the inputs its host declares, maps each input to the plate's own (the kit's uniforms,
or params) on the tree, never on the text, leaves a comment at every declaration it
changed, and assembles a plate: header, kit stamps, params, the shader's declarations
as printed by the writer, and a `plate()` that calls the shader's entry point. The
result is loaded back as any plate is (front end, schema, glslang), so what `forma
import` writes is what `forma port`, `check` and `stress` take unchanged.
"""
