<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InputShaper" guid="{d0ac1fc3-9b6b-a692-c410-99eabca32ae8}" description="Causal input-shaping filter (ZV family, EI, MZV, one-, two- and three-hump EI, specified insensitivity over a band; one or two modes) for the x and y axes of an overhead crane, with fixed delays or delays that track a changing frequency" generationTool="antisway 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="InputShaper" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ShaperDesign">
      <Enumeration>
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
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard)"/>
    <Category name="logStatusError" description="Errors: refused values, illegal call sequences, failed checks"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal failure of the FMU"/>
    <Category name="logCalls" description="Debug trace of every fmi2 function call"/>
    <Category name="logEvents" description="Model Exchange: why the FMU asks to end the simulation (terminateSimulation)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="shaper" valueReference="0" description="Shaper design" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ShaperDesign" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="f_n" valueReference="1" description="Design frequency of the mode to cancel (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.3153"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="2" description="Design damping ratio of the mode, in [0, 1) (curve-fitted EI designs: [0, 0.3] or [0, 0.2])" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_tol" valueReference="3" description="Tolerated residual vibration of the EI shapers (EI, SinghoseEI, TwoHumpEI, ThreeHumpEI) (fraction)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="u_x" valueReference="4" description="Command to shape, x axis" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u_y" valueReference="5" description="Command to shape, y axis" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_x" valueReference="6" description="Shaped command, x axis: sum A_i u_x(t - t_i)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_y" valueReference="7" description="Shaped command, y axis: sum A_i u_y(t - t_i)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="n_impulses" valueReference="8" description="Number of impulses of the designed shaper" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="9" description="Shaper duration: time of the last impulse" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="V_design" valueReference="10" description="Residual vibration of the designed shaper at the design frequency and damping (fraction)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="I_5" valueReference="11" description="Insensitivity: width of the band of omega/omega_n where the residual vibration is at most 5 %" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="track_frequency" valueReference="12" description="Follow the input f_n_in instead of f_n: each delay tau_k solves integral over [t - tau_k, t] of f_n_in = f_n t_k" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="jacobian_form" valueReference="13" description="With track_frequency: y = sum A_k (1 - tau_k&apos;) u(t - tau_k), which keeps the integral of u (use on accelerations); false: y = sum A_k u(t - tau_k), which keeps a settled value (positions, velocities)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="f_n_min" valueReference="14" description="Lowest f_n_in accepted with track_frequency (&gt; 0): the input history kept covers the delays at this frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="f_n_in" valueReference="15" description="Frequency to track (with track_frequency), &gt;= f_n_min; over each step the shaper&apos;s frequency moves linearly to it. 0 stands for no value yet (some masters start connected inputs at 0): the shaper keeps its current frequency" causality="input" variability="continuous">
      <Real unit="Hz" start="0.3153"/>
    </ScalarVariable>
    <ScalarVariable name="duration_max" valueReference="16" description="Longest delay the shaper may need (&gt; 0): a design that lasts longer (with track_frequency: whose delays at f_n_min would) is refused, and the SI design searches up to it; it bounds the input history kept to duration_max / step pieces per axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="shaper_item" valueReference="17" description="shaper as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps shaper; an item number 1 (none) .. 11 (SI) overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="11" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shortfall_x" valueReference="18" description="With track_frequency and jacobian_form on an acceleration: the displacement the x axis has lost so far because the delays changed while it moved (m, signed like the move: the carts end this much short). Connect to MotionProfile&apos;s extension_x to end on target. 0 otherwise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="shortfall_y" valueReference="19" description="As shortfall_x, for the y axis" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="f_low" valueReference="20" description="Lowest frequency of the band the SI shaper covers (&gt; 0), with damping zeta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="f_high" valueReference="21" description="Highest frequency of the band the SI shaper covers (&gt;= f_low; = f_low for one frequency)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="shaper2" valueReference="22" description="Shaper design for a second mode (none: one mode); the output is the first design convolved with it, and two SI modes are designed together over both bands" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ShaperDesign" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="f_n2" valueReference="23" description="Design frequency of the second mode (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="zeta2" valueReference="24" description="Damping ratio of the second mode, in [0, 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_low2" valueReference="25" description="Lowest frequency of the second mode&apos;s SI band (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="f_high2" valueReference="26" description="Highest frequency of the second mode&apos;s SI band (&gt;= f_low2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="shaper2_item" valueReference="27" description="shaper2 as an Integer, for importers that cannot set Enumeration variables: 0 (default) keeps shaper2; an item number 1 (none) .. 11 (SI) overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="11" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_band" valueReference="28" description="Largest residual vibration of the designed shaper over [f_low, f_high] (damping zeta) and, with shaper2 other than none, over [f_low2, f_high2] (zeta2) too (fraction; at most V_tol for SI)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="5"/>
      <Unknown index="8" dependencies="6"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="29"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
