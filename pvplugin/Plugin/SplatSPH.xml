<ServerManagerConfiguration>
  <!-- SplatSPH filters (vtkfilters/SplatFilters). Every length that defaults to 0 is derived in
       RequestData from the frame's field data (ParticleSpacing, SmoothingLength), as documented
       in each property. Definitions of the metrics: docs/metrics.md. -->
  <ProxyGroup name="filters">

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

  </ProxyGroup>
</ServerManagerConfiguration>
