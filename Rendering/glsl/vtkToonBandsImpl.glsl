// SPDX-FileCopyrightText: Copyright (c) ToonVTK developers
// SPDX-License-Identifier: BSD-3-Clause
  // ToonVTK: cel shading (vtkDistanceBinnedToonPainter). Runs after VTK's own
  // lighting, which left the summed light of all lights in `diffuse` and
  // `specular`; both are rescaled to their banded level, keeping their colour.
  {
    float toonLevel = toonLightLevel(diffuse, diffuseColor);
    float toonBanded = toonBand(toonLevel, toonBandCount());
    vec3 toonDiffuse = toonLevel > 0.0001 ? diffuse * (toonBanded / toonLevel)
                                          : diffuseColor * toonBanded;
#if defined(TOON_QUANTIZE_SPECULAR)
    float toonSpecLevel = toonLightLevel(specular, specularColor);
    float toonSpecBanded = toonQuantizeSpecularLevel(toonSpecLevel, toonSpecularBands);
    vec3 toonSpecular = toonSpecLevel > 0.0001 ? specular * (toonSpecBanded / toonSpecLevel)
                                               : vec3(0.0);
#else
    vec3 toonSpecular = specular;
#endif
    gl_FragData[0] = vec4(ambientColor + toonDiffuse + toonSpecular, opacity);
  }
