<ServerManagerConfiguration>
  <!-- SplatSPH filters (vtkfilters/SplatFilters). Every length that defaults to 0 is derived in
       RequestData from the frame's field data (ParticleSpacing, SmoothingLength), as documented
       in each property. Definitions of the metrics: docs/metrics.md. -->
  <ProxyGroup name="filters">

    <!-- ================================================================ Splat Phase Front -->
    <SourceProxy name="SplatPhaseFront" class="vtkSplatPhaseFront" label="Splat Phase Front">
      <Documentation
        long_help="Solidification front of a SplatSPH frame: the iso-line (2D) or iso-surface (3D) of the SPH-interpolated liquid fraction."
        short_help="Solidification front (liquid-fraction contour) and its height above the substrate.">
        The droplet particles' LiquidFraction is SPH-interpolated (cubic spline kernel, h =
        SmoothingLength, volumes m/rho) onto a regular grid covering the droplet, Shepard-normalised
        and contoured at Liquid Fraction Level. The contour is kept only where the Shepard sum is at
        least Shepard Sum Threshold, so the free surface gives no front. Output "Front": the front with
        field data FrontHeightMin/Mean/Max (heights above the substrate, NaN without a front).
        Output "Interpolation Grid": the grid with LiquidFraction and ShepardSum.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A SplatSPH frame (docs/output-format.md): particles with Mass, Density, LiquidFraction and Phase.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LiquidFractionLevel" command="SetLiquidFractionLevel" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Liquid fraction of the front (0 solid, 1 liquid).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GridSpacing" command="SetGridSpacing" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Spacing of the interpolation grid, m. 0: ParticleSpacing from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" command="SetSmoothingLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Kernel smoothing length of the interpolation, m. 0: SmoothingLength from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShepardSumThreshold" command="SetShepardSumThreshold" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Keep the front only where the Shepard sum (kernel volume coverage) is at least this.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Front" index="0"/>
      <OutputPort name="Interpolation Grid" index="1"/>
      <Hints>
        <ShowInMenu category="SplatSPH"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ Splat Cross Section -->
    <SourceProxy name="SplatCrossSection" class="vtkSplatCrossSection" label="Splat Cross Section">
      <Documentation
        long_help="Particles in a slab around a vertical section plane of the splat, and the splat's thickness profile along it."
        short_help="Section X-X', Y-Y' or a user plane: slab of particles and thickness profile.">
        The section plane is X-X' (through the main splat's mass centroid, containing the tangential
        impact direction and the substrate normal), Y-Y' (through the centroid, perpendicular to X-X')
        or a Custom plane set with the plane widget (it must not be parallel to the substrate). Seed
        paper Fig. 7: X-X' is asymmetric after an inclined impact, Y-Y' symmetric. Output "Slab": the
        particles within Slab Width / 2 of the plane, with all their arrays. Output "Thickness
        Profile": polylines of the top surface height against the position along the section axis
        (point arrays Position and Thickness; field data SectionOrigin, SectionNormal, SectionAxis).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A SplatSPH frame (docs/output-format.md): particles with Kind, Mass and Phase.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SectionMode" command="SetSectionMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X-X' (along the impact direction)"/>
          <Entry value="1" text="Y-Y' (across the impact direction)"/>
          <Entry value="2" text="Custom plane"/>
        </EnumerationDomain>
        <Documentation>Which section: X-X' and Y-Y' pass through the main splat's mass centroid and follow the frame's geometry; Custom uses Origin and Normal (the plane widget).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>A point of the custom section plane, m (default: the centre of the input's bounds).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3" default_values="0 1 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>Normal of the custom section plane (default +y, the X-X' section of a normal impact); must not be parallel to the substrate normal.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Section Plane" panel_widget="InteractivePlane">
        <Property function="Origin" name="Origin"/>
        <Property function="Normal" name="Normal"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SectionMode" value="2"/>
        </Hints>
      </PropertyGroup>
      <DoubleVectorProperty name="SlabWidth" command="SetSlabWidth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Full width of the slab of particles kept around the plane, m. 0: SmoothingLength from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BinSize" command="SetBinSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Width of the thickness-profile bins along the section axis, m. 0: ParticleSpacing from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LinkLength" command="SetLinkLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Link length of the clustering that finds the main splat, m. 0: 1.5 x ParticleSpacing from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContactHeight" command="SetContactHeight" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>A cluster touches the substrate if one particle centre is this close to the substrate plane, m. 0: ParticleSpacing from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Slab" index="0"/>
      <OutputPort name="Thickness Profile" index="1"/>
      <Hints>
        <ShowInMenu category="SplatSPH"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ Splat Fragments -->
    <SourceProxy name="SplatFragments" class="vtkSplatFragments" label="Splat Fragments">
      <Documentation
        long_help="Clusters of droplet particles: the main splat, ejected fragments, debris, and whether the frame splashed."
        short_help="Main splat, ejecta and splash verdict; the fragment metrics table on its own output port.">
        The droplet particles (Kind = 0) are clustered by distance (Link Length). The main splat is the
        most massive cluster touching the substrate; other clusters with at least Min Fragment
        Particles particles are ejecta, smaller ones debris. The frame splashed when the ejecta carry
        more than Splash Threshold of the droplet mass (docs/metrics.md). Output "Particles": the input
        with ClusterId (-1 substrate) and FragmentRole (-1 substrate, 0 main splat, 1 ejecta, 2 debris).
        Output "Fragment Metrics": a one-row table (Fragments, EjectedMassFraction, DebrisMassFraction,
        SauterMeanDiameter, Splashed, Clusters, MainSplatParticles, MainSplatMass,
        MainTouchesSubstrate, DropletMass).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A SplatSPH frame (docs/output-format.md): particles with Kind and Mass.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LinkLength" command="SetLinkLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Link length of the droplet clustering, m. 0: 1.5 x ParticleSpacing from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContactHeight" command="SetContactHeight" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>A cluster touches the substrate if one particle centre is this close to the substrate plane, m. 0: ParticleSpacing from the frame's field data.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinFragmentParticles" command="SetMinFragmentParticles" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Detached clusters with fewer particles count as debris, not as ejected fragments.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SplashThreshold" command="SetSplashThreshold" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The frame counts as splashed when the ejected fragments carry more than this fraction of the droplet mass.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Particles" index="0"/>
      <OutputPort name="Fragment Metrics" index="1"/>
      <Hints>
        <ShowInMenu category="SplatSPH"/>
      </Hints>
    </SourceProxy>

    <!-- ================================================================ Splat Metrics -->
    <SourceProxy name="SplatMetrics" class="vtkSplatMetrics" label="Splat Metrics">
      <Documentation
        long_help="One-row table of splat metrics of a SplatSPH frame, or one row per time step (Over Time)."
        short_help="Splat metrics table (D, flattening ratio, thickness, phase fractions, fragments).">
        Computes, for the current frame, the effective diameter D, the flattening ratio xi = D/d
        (Eq. 19 of the seed paper), major and minor axes and aspect ratio of the footprint, maximum
        and mean thickness, footprint area and centroid, the solid/mushy/liquid mass fractions,
        the phase-front height, the spreading speed and the fragment statistics. With Over Time
        on, it walks every time step of its input and returns one row per step (as Plot Data
        Over Time does). Lengths left at 0 are derived from the frame's field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A SplatSPH frame (docs/output-format.md): particles with Phase, Kind, Mass, LiquidFraction.</Documentation>
      </InputProperty>
      <IntVectorProperty name="OverTime" command="SetOverTime" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Walk all time steps of the input and return one row per step (SpreadingSpeed = dD/dt between rows). Off: one row for the current time.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LinkLength" command="SetLinkLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Link length of the droplet clustering, m. 0: 1.5 x ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContactHeight" command="SetContactHeight" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>A cluster touches the substrate if one particle centre is this close to it, m. 0: ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinFragmentParticles" command="SetMinFragmentParticles" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Detached clusters with fewer particles count as debris, not as ejected fragments.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SplashThreshold" command="SetSplashThreshold" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The impact counts as a splash when the ejected mass fraction exceeds this.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FootprintCellSize" command="SetFootprintCellSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Cell size of the footprint occupancy grid, m. 0: ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FootprintCloseGaps" command="SetFootprintCloseGaps" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Close one-cell gaps and fill holes of the footprint grid before measuring it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeFrontHeight" command="SetComputeFrontHeight" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Compute the phase-front height (SPH interpolation of the liquid fraction and a contour).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FrontGridSpacing" command="SetFrontGridSpacing" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Spacing of the phase-front interpolation grid, m. 0: ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SplatSPH"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>


    <!-- ================================================================ Splat Metrics Over Time -->
    <SourceProxy name="SplatMetricsOverTime" class="vtkSplatMetrics" label="Splat Metrics Over Time">
      <Documentation
        long_help="Splat metrics of every time step of a SplatSPH run: one row per step (Splat Metrics with Over Time on)."
        short_help="Splat metrics against time: one row per time step, shown as a line chart.">
        Computes, for the current frame, the effective diameter D, the flattening ratio xi = D/d
        (Eq. 19 of the seed paper), major and minor axes and aspect ratio of the footprint, maximum
        and mean thickness, footprint area and centroid, the solid/mushy/liquid mass fractions,
        the phase-front height, the spreading speed and the fragment statistics. With Over Time
        on, it walks every time step of its input and returns one row per step (as Plot Data
        Over Time does). Lengths left at 0 are derived from the frame's field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A SplatSPH frame (docs/output-format.md): particles with Phase, Kind, Mass, LiquidFraction.</Documentation>
      </InputProperty>
      <IntVectorProperty name="OverTime" command="SetOverTime" number_of_elements="1" default_values="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Walk all time steps of the input and return one row per step (SpreadingSpeed = dD/dt between rows). Off: one row for the current time.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LinkLength" command="SetLinkLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Link length of the droplet clustering, m. 0: 1.5 x ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContactHeight" command="SetContactHeight" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>A cluster touches the substrate if one particle centre is this close to it, m. 0: ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MinFragmentParticles" command="SetMinFragmentParticles" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Detached clusters with fewer particles count as debris, not as ejected fragments.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SplashThreshold" command="SetSplashThreshold" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The impact counts as a splash when the ejected mass fraction exceeds this.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FootprintCellSize" command="SetFootprintCellSize" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Cell size of the footprint occupancy grid, m. 0: ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FootprintCloseGaps" command="SetFootprintCloseGaps" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Close one-cell gaps and fill holes of the footprint grid before measuring it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeFrontHeight" command="SetComputeFrontHeight" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Compute the phase-front height (SPH interpolation of the liquid fraction and a contour).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FrontGridSpacing" command="SetFrontGridSpacing" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Spacing of the phase-front interpolation grid, m. 0: ParticleSpacing from the field data.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SplatSPH"/>
        <View type="XYChartView"/>
        <Plotable/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
