<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="InputShaper" instantiationToken="{29ca7b5e-270a-8abd-332a-3fa52e8a5aeb}" description="Causal input-shaping filter (ZV family, EI, MZV, one-, two- and three-hump EI, specified insensitivity over a band; one or two modes) for the x and y axes of an overhead crane, with fixed delays or delays that track a changing frequency" generationTool="antisway 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="InputShaper" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="s" unit="s"/>
    <EnumerationType name="ShaperDesign">
      <Item name="none" value="1" description="No shaping: the command passes through unchanged."/>
      <Item name="ZV" value="2" description="Zero vibration: 2 impulses over half a period, no residual sway at the design frequency."/>
      <Item name="ZVD" value="3" description="Zero vibration and derivative: 3 impulses over one period, robust to frequency errors."/>
      <Item name="ZVDD" value="4" description="ZVD with zero second derivative: 4 impulses over 1.5 periods, more robust still."/>
      <Item name="ZVDDD" value="5" description="ZVD with zero second and third derivatives: 5 impulses over 2 periods, the most robust of the ZV family."/>
      <Item name="EI" value="6" description="Extra-insensitive: 3 impulses over one period, V_tol residual at the design frequency, a wide V_tol band."/>
      <Item name="MZV" value="7" description="Modified ZV: 3 impulses over 3/4 period, no residual sway at the design mode, shorter than ZVD."/>
      <Item name="SinghoseEI" value="8" description="Singhose&apos;s EI: 3 impulses over one period, V_tol at the design frequency; exact when damped, zeta &lt;= 0.3."/>
      <Item name="TwoHumpEI" value="9" description="Two-hump EI: 4 impulses over 1.5 periods, two V_tol humps, very wide band; V_tol 5 % if zeta &gt; 0 (&lt;= 0.3)."/>
      <Item name="ThreeHumpEI" value="10" description="Three-hump EI: 5 impulses over 2 periods, three V_tol humps, widest band; V_tol 5 % if zeta &gt; 0 (&lt;= 0.2)."/>
      <Item name="SI" value="11" description="Specified insensitivity: the shortest shaper with V &lt;= V_tol over the whole band [f_low, f_high], designed at initialization."/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi3Discard)"/>
    <Category name="logStatusError" description="Errors: refused values, illegal call sequences, failed checks"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal failure of the FMU"/>
    <Category name="logCalls" description="Debug trace of every fmi3 function call"/>
    <Category name="logEvents" description="Model Exchange: why the FMU asks to end the simulation (terminateSimulation)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="29" description="Simulation time" causality="independent" variability="continuous"/>
    <Enumeration name="shaper" valueReference="0" description="Shaper design" causality="parameter" variability="fixed" initial="exact" declaredType="ShaperDesign" start="2"/>
    <Float64 name="f_n" valueReference="1" description="Design frequency of the mode to cancel (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="0.3153"/>
    <Float64 name="zeta" valueReference="2" description="Design damping ratio of the mode, in [0, 1) (curve-fitted EI designs: [0, 0.3] or [0, 0.2])" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="V_tol" valueReference="3" description="Tolerated residual vibration of the EI shapers (EI, SinghoseEI, TwoHumpEI, ThreeHumpEI) (fraction)" causality="parameter" variability="fixed" initial="exact" start="0.05"/>
    <Float64 name="u_x" valueReference="4" description="Command to shape, x axis" causality="input" variability="continuous" start="0"/>
    <Float64 name="u_y" valueReference="5" description="Command to shape, y axis" causality="input" variability="continuous" start="0"/>
    <Float64 name="y_x" valueReference="6" description="Shaped command, x axis: sum A_i u_x(t - t_i)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y_y" valueReference="7" description="Shaped command, y axis: sum A_i u_y(t - t_i)" causality="output" variability="continuous" initial="calculated"/>
    <Int32 name="n_impulses" valueReference="8" description="Number of impulses of the designed shaper" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="duration" valueReference="9" description="Shaper duration: time of the last impulse" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s"/>
    <Float64 name="V_design" valueReference="10" description="Residual vibration of the designed shaper at the design frequency and damping (fraction)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="I_5" valueReference="11" description="Insensitivity: width of the band of omega/omega_n where the residual vibration is at most 5 %" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Boolean name="track_frequency" valueReference="12" description="Follow the input f_n_in instead of f_n: each delay tau_k solves integral over [t - tau_k, t] of f_n_in = f_n t_k" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="jacobian_form" valueReference="13" description="With track_frequency: y = sum A_k (1 - tau_k&apos;) u(t - tau_k), which keeps the integral of u (use on accelerations); false: y = sum A_k u(t - tau_k), which keeps a settled value (positions, velocities)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="f_n_min" valueReference="14" description="Lowest f_n_in accepted with track_frequency (&gt; 0): the input history kept covers the delays at this frequency" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="0.05"/>
    <Float64 name="f_n_in" valueReference="15" description="Frequency to track (with track_frequency), &gt;= f_n_min; over each step the shaper&apos;s frequency moves linearly to it. 0 stands for no value yet (some masters start connected inputs at 0): the shaper keeps its current frequency" causality="input" variability="continuous" declaredType="Hz" start="0.3153"/>
    <Float64 name="duration_max" valueReference="16" description="Longest delay the shaper may need (&gt; 0): a design that lasts longer (with track_frequency: whose delays at f_n_min would) is refused, and the SI design searches up to it; it bounds the input history kept to duration_max / step pieces per axis" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="60"/>
    <Int32 name="shaper_item" valueReference="17" description="shaper as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps shaper; an item number 1 (none) .. 11 (SI) overrides it" causality="parameter" variability="fixed" initial="exact" min="0" max="11" start="0"/>
    <Float64 name="shortfall_x" valueReference="18" description="With track_frequency and jacobian_form on an acceleration: the displacement the x axis has lost so far because the delays changed while it moved (m, signed like the move: the carts end this much short). Connect to MotionProfile&apos;s extension_x to end on target. 0 otherwise" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="shortfall_y" valueReference="19" description="As shortfall_x, for the y axis" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="f_low" valueReference="20" description="Lowest frequency of the band the SI shaper covers (&gt; 0), with damping zeta" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="0.25"/>
    <Float64 name="f_high" valueReference="21" description="Highest frequency of the band the SI shaper covers (&gt;= f_low; = f_low for one frequency)" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="0.4"/>
    <Enumeration name="shaper2" valueReference="22" description="Shaper design for a second mode (none: one mode); the output is the first design convolved with it, and two SI modes are designed together over both bands" causality="parameter" variability="fixed" initial="exact" declaredType="ShaperDesign" start="1"/>
    <Float64 name="f_n2" valueReference="23" description="Design frequency of the second mode (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="1"/>
    <Float64 name="zeta2" valueReference="24" description="Damping ratio of the second mode, in [0, 1)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="f_low2" valueReference="25" description="Lowest frequency of the second mode&apos;s SI band (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="0.9"/>
    <Float64 name="f_high2" valueReference="26" description="Highest frequency of the second mode&apos;s SI band (&gt;= f_low2)" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" start="1.1"/>
    <Int32 name="shaper2_item" valueReference="27" description="shaper2 as an Integer, for importers that cannot set Enumeration variables: 0 (default) keeps shaper2; an item number 1 (none) .. 11 (SI) overrides it" causality="parameter" variability="fixed" initial="exact" min="0" max="11" start="0"/>
    <Float64 name="V_band" valueReference="28" description="Largest residual vibration of the designed shaper over [f_low, f_high] (damping zeta) and, with shaper2 other than none, over [f_low2, f_high2] (zeta2) too (fraction; at most V_tol for SI)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies="4"/>
    <Output valueReference="7" dependencies="5"/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="28"/>
  </ModelStructure>
</fmiModelDescription>
