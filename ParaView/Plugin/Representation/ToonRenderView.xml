<!-- SPDX-FileCopyrightText: Copyright (c) ToonVTK developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The ToonVTK plugin's server-manager XML: the "Toon Render View". ToonRenderView is
     RenderView (every property of a Render View is kept) with the screen outline's
     properties below, as ParaView's RenderViewWithEDL is RenderView with its pass. -->
<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <RenderViewProxy name="ToonRenderView" class="vtkToonRenderView"
                     label="Toon Render View"
                     processes="client|renderserver|dataserver"
                     base_proxygroup="views"
                     base_proxyname="RenderView">
      <Documentation>
        A Render View that can ink a screen-space outline: contours, depth jumps and creases
        found in the rendered depth picture, each line as wide as its camera distance says.
        It is on while Screen Outline is on or a visible Toon Surface has Outline Kind
        Screen, and it inks everything visible in the view. Under parallel rendering it
        runs on the composited picture, so the ranks' pieces show no seams.
      </Documentation>

      <IntVectorProperty name="ScreenOutline" label="Screen Outline" command="SetScreenOutline"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Ink the screen outline over everything in the view. Off, it is still drawn while a
          visible Toon Surface has Outline Kind Screen.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineColor" label="Screen Outline Color"
                            command="SetScreenOutlineColor" number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>The lines' colour (black by default).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ScreenOutlineWidthMapping" label="Screen Outline Width Mapping"
                         command="SetScreenOutlineWidthMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="K/d"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="Log"/>
        </EnumerationDomain>
        <Documentation>
          How each line pixel's camera distance d gives its width in pixels: K/d, Linear
          (Maximum Width at Near falling to Minimum Width at Far) or Log, as Toon Surface's
          Band Mapping.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineWidthK" label="Screen Outline Width K"
                            command="SetScreenOutlineWidthK" number_of_elements="1"
                            default_values="5">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>
          K of K/d: the width in pixels at distance 1 (scene sizes, the diagonal of all
          visible data, unless in world units). Must be positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineNear" label="Screen Outline Near"
                            command="SetScreenOutlineNear" number_of_elements="1"
                            default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          For Linear and Log: the distance at which lines get the Maximum Width. Must be
          positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineFar" label="Screen Outline Far"
                            command="SetScreenOutlineFar" number_of_elements="1"
                            default_values="4.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          For Linear and Log: the distance at which lines get the Minimum Width. Must be
          positive.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineMinimumWidth"
                            label="Screen Outline Minimum Width"
                            command="SetScreenOutlineMinimumWidth" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1" max="64"/>
        <Documentation>The thinnest line, in pixels (1 to 64).</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineMaximumWidth"
                            label="Screen Outline Maximum Width"
                            command="SetScreenOutlineMaximumWidth" number_of_elements="1"
                            default_values="4">
        <DoubleRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          The thickest line, in pixels (1 to 64); it also bounds the outline's cost per
          frame.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineFeatureAngle"
                            label="Screen Outline Feature Angle"
                            command="SetScreenOutlineFeatureAngle" number_of_elements="1"
                            default_values="30" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Creases are inked where the surface's normals differ by more than this angle, in
          degrees (180: no creases).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ScreenOutlineDepthThreshold"
                            label="Screen Outline Depth Threshold"
                            command="SetScreenOutlineDepthThreshold" number_of_elements="1"
                            default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          A depth jump is inked where a neighbour lies off a pixel's tangent plane by more
          than this fraction of the camera distance (an object in front of another).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ScreenOutlineWorldUnits"
                         label="Screen Outline Distances In World Units"
                         command="SetScreenOutlineWorldUnits" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Width K, Near and Far in the data's own units instead of scene sizes.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ToonScreenOutlineAfterCompositing"
                         label="Toon Screen Outline After Compositing"
                         command="SetScreenOutlineAfterCompositing" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          In parallel rendering, the outline is found in the composited picture of all
          ranks, so the cuts between their pieces get no line. Off: each rank inks its own
          picture before compositing, with lines along the cuts; for checking only.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ToonScreenOutlineActive" label="Toon Screen Outline Active"
                         command="GetScreenOutlineActive" information_only="1"
                         number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>1 when the last render inked the screen outline.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Toon Screen Outline">
        <Property name="ScreenOutline"/>
        <Property name="ScreenOutlineColor" panel_widget="color_selector"/>
        <Property name="ScreenOutlineWidthMapping"/>
        <Property name="ScreenOutlineWidthK"/>
        <Property name="ScreenOutlineNear"/>
        <Property name="ScreenOutlineFar"/>
        <Property name="ScreenOutlineMinimumWidth"/>
        <Property name="ScreenOutlineMaximumWidth"/>
        <Property name="ScreenOutlineFeatureAngle"/>
        <Property name="ScreenOutlineDepthThreshold"/>
        <Property name="ScreenOutlineWorldUnits"/>
        <Property name="ToonScreenOutlineAfterCompositing"/>
      </PropertyGroup>
    <!-- End of ToonRenderView -->
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
