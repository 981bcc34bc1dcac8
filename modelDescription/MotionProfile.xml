<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MotionProfile" guid="{e1451865-1731-384f-d0e7-f10247e97ad6}" description="Reference command of a two-axis crane move: a trapezoidal (or, for a short move, triangular) velocity profile per axis, both axes starting together, exact at any communication step" generationTool="antisway 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="MotionProfile" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="MotionProfile" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi2Discard)"/>
    <Category name="logStatusError" description="Errors: refused values, illegal call sequences, failed checks"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal failure of the FMU"/>
    <Category name="logCalls" description="Debug trace of every fmi2 function call"/>
    <Category name="logEvents" description="Model Exchange: why the FMU asks to end the simulation (terminateSimulation)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="X" valueReference="0" description="Target displacement of the x axis (girder) from its start position; negative moves backwards, 0 not at all" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="Y" valueReference="1" description="Target displacement of the y axis (trolley) from its start position; negative moves backwards, 0 not at all" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="v_max" valueReference="2" description="Cruise velocity of both axes (&gt; 0); a move too short to reach it is triangular" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="0.525"/>
    </ScalarVariable>
    <ScalarVariable name="a_max" valueReference="3" description="Acceleration and deceleration of both axes (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="0.105"/>
    </ScalarVariable>
    <ScalarVariable name="t_start" valueReference="4" description="Time at which both axes start moving" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref" valueReference="5" description="Position reference, x axis: 0 before t_start, X from the end of its move" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_ref" valueReference="6" description="Position reference, y axis: 0 before t_start, Y from the end of its move" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_x_ref" valueReference="7" description="Velocity reference, x axis: the derivative of x_ref" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_y_ref" valueReference="8" description="Velocity reference, y axis: the derivative of y_ref" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_x_ref" valueReference="9" description="Acceleration reference, x axis: +-a_max or 0; at a corner the value of the segment that starts there" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_y_ref" valueReference="10" description="Acceleration reference, y axis: +-a_max or 0; at a corner the value of the segment that starts there" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="done" valueReference="11" description="True once both axes are at rest at their targets" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="12" description="Duration of the move: time from t_start until both axes have finished" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="hoist_start" valueReference="13" description="Hoist: centre of the blend in which the rope speed rises (finite)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="hoist_change" valueReference="14" description="Hoist: rope length change, negative to hoist up (finite); 0, the default, is no hoist" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hoist_speed" valueReference="15" description="Hoist: rope speed between the blends (&gt; 0); the hoist lasts |hoist_change| / hoist_speed between the blends&apos; centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="hoist_blend" valueReference="16" description="Hoist: duration of each half-cosine blend of the rope speed, centred on its corner, in [0, |hoist_change| / hoist_speed]; the rope travels exactly hoist_change" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="l_dot_ref" valueReference="17" description="Rope speed reference (positive paying out), for the crane&apos;s l_dot" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="l_ddot_ref" valueReference="18" description="Rope acceleration reference: the derivative of l_dot_ref" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="extend_cruise" valueReference="19" description="Let the inputs extension_x and extension_y lengthen each axis&apos;s cruise while it has not begun braking (false: they are ignored and the move is the closed-form trapezoid)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="extension_x" valueReference="20" description="With extend_cruise: extra displacement of the x axis, signed like X (in the direction of the move it lengthens the cruise, against it shortens it), taken at the peak velocity before braking and fixed once braking begins; e.g. InputShaper&apos;s shortfall_x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="extension_y" valueReference="21" description="As extension_x, for the y axis" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
