<!-- SPDX-FileCopyrightText: Copyright (c) ToonVTK developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The ToonVTK plugin's server-manager XML: the "Toon Surface" representation.
     ToonSurfaceRepresentation is SurfaceRepresentation (every property of "Surface" is
     shared) with the cel-shading properties below; the extensions add it to the
     representation list of every geometry source, next to "Surface". -->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="ToonSurfaceRepresentation"
                         class="vtkToonSurfaceRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        Surface, cel shaded: the light is clamped into a few bands chosen from the camera
        distance (near data gets many, far data few), with a silhouette or hull outline whose
        width follows the distance too. Colouring, opacity and selection work as for Surface.
      </Documentation>

      <IntVectorProperty name="BandMapping" label="Band Mapping" command="SetBandMappingMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="K/d"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="Log"/>
        </EnumerationDomain>
        <Documentation>
          How the camera distance d picks the number of shading bands: K/d (K divided by d),
          Linear (Maximum Bands at Band Near falling to Minimum Bands at Band Far) or Log
          (X-Toon's 1 - log(d / near) / log(far / near) between the same two). The outline
          width uses the same rule with its own K and range.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="BandK" label="Band K" command="SetBandK"
                            number_of_elements="1" default_values="10.5">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>
          K of K/d: the band count at distance 1. Distances are in scene sizes (the data's
          bounds diagonal) unless Distances In World Units is on: 10.5 gives 8 bands up to
          1.3 scene sizes away and 2 bands beyond 4.2. Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BandNear" label="Band Near" command="SetBandNear"
                            number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          For Linear and Log: the distance (scene sizes unless in world units) at which the
          count is Maximum Bands and the outline Maximum Outline Width. Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="BandFar" label="Band Far" command="SetBandFar"
                            number_of_elements="1" default_values="4.5">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          For Linear and Log: the distance (scene sizes unless in world units) at which the
          count is Minimum Bands and the outline Minimum Outline Width. Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MinimumBands" label="Minimum Bands" command="SetMinimumBands"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>The fewest shading bands, however far the data is (1 to 64).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumBands" label="Maximum Bands" command="SetMaximumBands"
                         number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          The most shading bands, however near the data is (1 to 64; below Minimum Bands it
          counts as Minimum Bands).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FixedBands" label="Fixed Bands" command="SetFixedBands"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>
          This many bands whatever the distance; 0 (the default) picks the count from the
          distance.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SpecularBands" label="Specular Bands" command="SetSpecularBands"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>
          Levels of the specular highlight (1 to 16; 1 is a hard spot). The highlight shows
          where Specular (Lighting) is above 0.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="QuantizeSpecular" label="Quantize Specular"
                         command="SetQuantizeSpecular" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Band the specular highlight into Specular Bands levels; off leaves VTK's smooth
          highlight.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SmoothBandTransitions" label="Smooth Band Transitions"
                         command="SetSmoothTransitions" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Blend between neighbouring band counts as the camera moves instead of switching
          from one count to the next.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutlineKind" label="Outline Kind" command="SetOutlineKind"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Silhouette"/>
          <Entry value="2" text="Hull"/>
          <Entry value="3" text="Screen"/>
          <Entry value="0" text="None"/>
        </EnumerationDomain>
        <Documentation>
          Silhouette: lines where the surface turns away from the camera, and on creases and
          borders. Hull: an inverted hull grown on screen around the surface (closed
          surfaces). Screen: the Toon Render View's screen-space outline, found in the
          rendered depth picture; being screen-space, it inks everything visible in the
          view, with the view's Screen Outline settings. In another view Screen draws no
          outline (with a warning). None: no outline.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="OutlineWidthK" label="Outline Width K"
                            command="SetOutlineWidthK" number_of_elements="1"
                            default_values="5">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>
          K of the outline width's K/d: the width in pixels at distance 1 (scene sizes unless
          in world units). Linear and Log use Band Near and Band Far. Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MinimumOutlineWidth" label="Minimum Outline Width"
                            command="SetMinimumOutlineWidth" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1" max="64"/>
        <Documentation>The thinnest outline, in pixels (1 to 64).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumOutlineWidth" label="Maximum Outline Width"
                            command="SetMaximumOutlineWidth" number_of_elements="1"
                            default_values="4">
        <DoubleRangeDomain name="range" min="1" max="64"/>
        <Documentation>The thickest outline, in pixels (1 to 64).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="OutlineColor" label="Outline Color" command="SetOutlineColor"
                            number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>The outline's colour (black by default).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="DistancesInWorldUnits" label="Distances In World Units"
                         command="SetWorldUnits" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Band K, Band Near, Band Far and Outline Width K in the data's own units instead of
          scene sizes (the bounds diagonal of the data), which make the same settings look
          the same on data in millimetres and in kilometres.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ToonGlobalDistances" label="Toon Global Distances"
                         command="SetGlobalDistances" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          In parallel (pvbatch, pvserver on several ranks), distances are measured to the
          whole data's bounds, reduced over all ranks, so every piece gets the same bands and
          line width. Off: each rank's piece uses its own bounds, which gives seams between
          pieces; for checking only.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ToonGhostCellOutline" label="Toon Ghost Cell Outline"
                         command="SetGhostCellOutline" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          In parallel, the outline is computed on each piece with one layer of ghost cells,
          so no line is drawn along piece boundaries that are not edges of the data. Off: the
          outline of each piece alone, with lines at the cuts; for checking only.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ToonBandCount" label="Toon Band Count"
                            command="GetBandCount" information_only="1"
                            number_of_elements="1" default_values="-1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The band count of the last render (-1 before the first).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ToonOutlineWidth" label="Toon Outline Width"
                            command="GetOutlineWidth" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>The outline width in pixels of the last render (0 without outline).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ToonSceneSize" label="Toon Scene Size"
                            command="GetSceneSize" information_only="1"
                            number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
        <Documentation>The scene size: the rendered data's bounds diagonal.</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>
        Adds "Toon Surface" (ToonSurfaceRepresentation) to the representation types.
      </Documentation>
      <RepresentationType subproxy="ToonSurfaceRepresentation" text="Toon Surface"/>
      <SubProxy>
        <Proxy name="ToonSurfaceRepresentation" proxygroup="representations"
               proxyname="ToonSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Toon Surface">
            <Property name="BandMapping"/>
            <Property name="BandK"/>
            <Property name="BandNear"/>
            <Property name="BandFar"/>
            <Property name="MinimumBands"/>
            <Property name="MaximumBands"/>
            <Property name="FixedBands"/>
            <Property name="SpecularBands"/>
            <Property name="QuantizeSpecular"/>
            <Property name="SmoothBandTransitions"/>
            <Property name="OutlineKind"/>
            <Property name="OutlineWidthK"/>
            <Property name="MinimumOutlineWidth"/>
            <Property name="MaximumOutlineWidth"/>
            <Property name="OutlineColor" panel_widget="color_selector"/>
            <Property name="DistancesInWorldUnits"/>
            <Property name="ToonGlobalDistances"/>
            <Property name="ToonGhostCellOutline"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Toon Surface"/>
            </Hints>
          </PropertyGroup>
          <Property name="ToonBandCount" panel_visibility="never"/>
          <Property name="ToonOutlineWidth" panel_visibility="never"/>
          <Property name="ToonSceneSize" panel_visibility="never"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>
        Adds "Toon Surface" (ToonSurfaceRepresentation) to the representation types.
      </Documentation>
      <RepresentationType subproxy="ToonSurfaceRepresentation" text="Toon Surface"/>
      <SubProxy>
        <Proxy name="ToonSurfaceRepresentation" proxygroup="representations"
               proxyname="ToonSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Toon Surface">
            <Property name="BandMapping"/>
            <Property name="BandK"/>
            <Property name="BandNear"/>
            <Property name="BandFar"/>
            <Property name="MinimumBands"/>
            <Property name="MaximumBands"/>
            <Property name="FixedBands"/>
            <Property name="SpecularBands"/>
            <Property name="QuantizeSpecular"/>
            <Property name="SmoothBandTransitions"/>
            <Property name="OutlineKind"/>
            <Property name="OutlineWidthK"/>
            <Property name="MinimumOutlineWidth"/>
            <Property name="MaximumOutlineWidth"/>
            <Property name="OutlineColor" panel_widget="color_selector"/>
            <Property name="DistancesInWorldUnits"/>
            <Property name="ToonGlobalDistances"/>
            <Property name="ToonGhostCellOutline"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Toon Surface"/>
            </Hints>
          </PropertyGroup>
          <Property name="ToonBandCount" panel_visibility="never"/>
          <Property name="ToonOutlineWidth" panel_visibility="never"/>
          <Property name="ToonSceneSize" panel_visibility="never"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "Toon Surface" (ToonSurfaceRepresentation) to the representation types.
      </Documentation>
      <RepresentationType subproxy="ToonSurfaceRepresentation" text="Toon Surface"/>
      <SubProxy>
        <Proxy name="ToonSurfaceRepresentation" proxygroup="representations"
               proxyname="ToonSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Toon Surface">
            <Property name="BandMapping"/>
            <Property name="BandK"/>
            <Property name="BandNear"/>
            <Property name="BandFar"/>
            <Property name="MinimumBands"/>
            <Property name="MaximumBands"/>
            <Property name="FixedBands"/>
            <Property name="SpecularBands"/>
            <Property name="QuantizeSpecular"/>
            <Property name="SmoothBandTransitions"/>
            <Property name="OutlineKind"/>
            <Property name="OutlineWidthK"/>
            <Property name="MinimumOutlineWidth"/>
            <Property name="MaximumOutlineWidth"/>
            <Property name="OutlineColor" panel_widget="color_selector"/>
            <Property name="DistancesInWorldUnits"/>
            <Property name="ToonGlobalDistances"/>
            <Property name="ToonGhostCellOutline"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Toon Surface"/>
            </Hints>
          </PropertyGroup>
          <Property name="ToonBandCount" panel_visibility="never"/>
          <Property name="ToonOutlineWidth" panel_visibility="never"/>
          <Property name="ToonSceneSize" panel_visibility="never"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="StructuredGridRepresentation">
      <Documentation>
        Adds "Toon Surface" (ToonSurfaceRepresentation) to the representation types.
      </Documentation>
      <RepresentationType subproxy="ToonSurfaceRepresentation" text="Toon Surface"/>
      <SubProxy>
        <Proxy name="ToonSurfaceRepresentation" proxygroup="representations"
               proxyname="ToonSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Toon Surface">
            <Property name="BandMapping"/>
            <Property name="BandK"/>
            <Property name="BandNear"/>
            <Property name="BandFar"/>
            <Property name="MinimumBands"/>
            <Property name="MaximumBands"/>
            <Property name="FixedBands"/>
            <Property name="SpecularBands"/>
            <Property name="QuantizeSpecular"/>
            <Property name="SmoothBandTransitions"/>
            <Property name="OutlineKind"/>
            <Property name="OutlineWidthK"/>
            <Property name="MinimumOutlineWidth"/>
            <Property name="MaximumOutlineWidth"/>
            <Property name="OutlineColor" panel_widget="color_selector"/>
            <Property name="DistancesInWorldUnits"/>
            <Property name="ToonGlobalDistances"/>
            <Property name="ToonGhostCellOutline"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Toon Surface"/>
            </Hints>
          </PropertyGroup>
          <Property name="ToonBandCount" panel_visibility="never"/>
          <Property name="ToonOutlineWidth" panel_visibility="never"/>
          <Property name="ToonSceneSize" panel_visibility="never"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>

  </ProxyGroup>
</ServerManagerConfiguration>
