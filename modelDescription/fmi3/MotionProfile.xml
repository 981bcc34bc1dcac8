<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="MotionProfile" instantiationToken="{5aee493b-802d-d9be-f26b-488f535daefa}" description="Reference command of a two-axis crane move: a trapezoidal (or, for a short move, triangular) velocity profile per axis, both axes starting together, exact at any communication step" generationTool="antisway 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="MotionProfile" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="MotionProfile" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="2" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi3Discard)"/>
    <Category name="logStatusError" description="Errors: refused values, illegal call sequences, failed checks"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal failure of the FMU"/>
    <Category name="logCalls" description="Debug trace of every fmi3 function call"/>
    <Category name="logEvents" description="Model Exchange: why the FMU asks to end the simulation (terminateSimulation)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="22" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="X" valueReference="0" description="Target displacement of the x axis (girder) from its start position; negative moves backwards, 0 not at all" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="8"/>
    <Float64 name="Y" valueReference="1" description="Target displacement of the y axis (trolley) from its start position; negative moves backwards, 0 not at all" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="4"/>
    <Float64 name="v_max" valueReference="2" description="Cruise velocity of both axes (&gt; 0); a move too short to reach it is triangular" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0" start="0.525"/>
    <Float64 name="a_max" valueReference="3" description="Acceleration and deceleration of both axes (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" start="0.105"/>
    <Float64 name="t_start" valueReference="4" description="Time at which both axes start moving" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0"/>
    <Float64 name="x_ref" valueReference="5" description="Position reference, x axis: 0 before t_start, X from the end of its move" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="y_ref" valueReference="6" description="Position reference, y axis: 0 before t_start, Y from the end of its move" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v_x_ref" valueReference="7" description="Velocity reference, x axis: the derivative of x_ref" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v_y_ref" valueReference="8" description="Velocity reference, y axis: the derivative of y_ref" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="a_x_ref" valueReference="9" description="Acceleration reference, x axis: +-a_max or 0; at a corner the value of the segment that starts there" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="a_y_ref" valueReference="10" description="Acceleration reference, y axis: +-a_max or 0; at a corner the value of the segment that starts there" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Boolean name="done" valueReference="11" description="True once both axes are at rest at their targets" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="duration" valueReference="12" description="Duration of the move: time from t_start until both axes have finished" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s"/>
    <Float64 name="hoist_start" valueReference="13" description="Hoist: centre of the blend in which the rope speed rises (finite)" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="5"/>
    <Float64 name="hoist_change" valueReference="14" description="Hoist: rope length change, negative to hoist up (finite); 0, the default, is no hoist" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="hoist_speed" valueReference="15" description="Hoist: rope speed between the blends (&gt; 0); the hoist lasts |hoist_change| / hoist_speed between the blends&apos; centres" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0" start="0.2"/>
    <Float64 name="hoist_blend" valueReference="16" description="Hoist: duration of each half-cosine blend of the rope speed, centred on its corner, in [0, |hoist_change| / hoist_speed]; the rope travels exactly hoist_change" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="0.2"/>
    <Float64 name="l_dot_ref" valueReference="17" description="Rope speed reference (positive paying out), for the crane&apos;s l_dot" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="l_ddot_ref" valueReference="18" description="Rope acceleration reference: the derivative of l_dot_ref" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Boolean name="extend_cruise" valueReference="19" description="Let the inputs extension_x and extension_y lengthen each axis&apos;s cruise while it has not begun braking (false: they are ignored and the move is the closed-form trapezoid)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="extension_x" valueReference="20" description="With extend_cruise: extra displacement of the x axis, signed like X (in the direction of the move it lengthens the cruise, against it shortens it), taken at the peak velocity before braking and fixed once braking begins; e.g. InputShaper&apos;s shortfall_x" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="extension_y" valueReference="21" description="As extension_x, for the y axis" causality="input" variability="continuous" declaredType="m" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
  </ModelStructure>
</fmiModelDescription>
