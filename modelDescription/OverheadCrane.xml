<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OverheadCrane" guid="{e77bc0b7-2982-b33e-6357-17084fb00bc4}" description="Nonlinear two-axis overhead crane (girder x, trolley y, spherical payload pendulum, optionally a hook block and rigging: two swing modes) with position, force or kinematic drive, integrated by RK4 or Dormand-Prince 5(4) or 8(5,3)" generationTool="antisway 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="OverheadCrane" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="OverheadCrane" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="DriveMode">
      <Enumeration>
        <Item name="position" value="1" description="PD position loop per axis, f = K_p (r - x) - K_d v, following x_ref and y_ref; saturated at f_max"/>
        <Item name="force" value="2" description="The inputs f_x and f_y are the drive forces; saturated at f_max"/>
        <Item name="kinematic" value="3" description="Ideal drive: the carts follow the accelerations a_x and a_y exactly; only the pendulum is integrated"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Solver">
      <Enumeration>
        <Item name="RK4" value="1" description="Classic Runge-Kutta 4 with fixed internal step h_int, the last sub-step landing on the communication point"/>
        <Item name="DormandPrince" value="2" description="Adaptive Dormand-Prince 5(4) with error control by rtol and atol"/>
        <Item name="Dop853" value="3" description="Adaptive Dormand-Prince 8(5,3) with error control by rtol and atol: about half the evaluations of DormandPrince at tight tolerances; while the inputs stay the same, DormandPrince steps past the communication points"/>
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
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="mode" valueReference="0" description="Drive mode: position (PD loop on x_ref, y_ref), force (f_x, f_y) or kinematic (a_x, a_y)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="DriveMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="M_x" valueReference="1" description="Mass moving along x (girder), payload excluded (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="M_y" valueReference="2" description="Mass moving along y (trolley), payload excluded (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="3" description="Payload mass, a point mass (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="7000"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="4" description="Initial rope length, rigid and massless, in [l_min, l_max]; hoisting (l_dot) changes it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="5" description="Gravitational acceleration (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="K_p_x" valueReference="6" description="Position gain of the x drive (&gt;= 0); default (M_x + m) w_c^2 with w_c = 5 sqrt(g/l)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1667700"/>
    </ScalarVariable>
    <ScalarVariable name="K_d_x" valueReference="7" description="Velocity gain of the x drive (&gt;= 0); default 2 0.7 (M_x + m) w_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="235728.157"/>
    </ScalarVariable>
    <ScalarVariable name="K_p_y" valueReference="8" description="Position gain of the y drive (&gt;= 0); default (M_y + m) w_c^2 with w_c = 5 sqrt(g/l)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="882900"/>
    </ScalarVariable>
    <ScalarVariable name="K_d_y" valueReference="9" description="Velocity gain of the y drive (&gt;= 0); default 2 0.7 (M_y + m) w_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="124797.2596"/>
    </ScalarVariable>
    <ScalarVariable name="f_max" valueReference="10" description="Limit on the magnitude of each axis&apos; drive force in position and force mode; 0 means no limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x_0" valueReference="11" description="Initial girder position (at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_0" valueReference="12" description="Initial trolley position (at rest)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_x_0" valueReference="13" description="Initial rope angle in the x-z plane, in (-90, 90) deg (zero rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_y_0" valueReference="14" description="Initial rope angle out of the x-z plane, in (-90, 90) deg (zero rate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="15" description="Integrator: RK4 (fixed step h_int), DormandPrince or Dop853 (adaptive, rtol and atol)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="h_int" valueReference="16" description="Internal step of RK4 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="17" description="Relative tolerance of DormandPrince and Dop853 (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.00000001"/>
    </ScalarVariable>
    <ScalarVariable name="atol" valueReference="18" description="Absolute tolerance of DormandPrince and Dop853, in the SI unit of each state (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.0000000001"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref" valueReference="19" description="Girder position reference (position mode)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_ref" valueReference="20" description="Trolley position reference (position mode)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_x" valueReference="21" description="Girder drive force (force mode)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_y" valueReference="22" description="Trolley drive force (force mode)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_x" valueReference="23" description="Girder acceleration (kinematic mode)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a_y" valueReference="24" description="Trolley acceleration (kinematic mode)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="25" description="Girder position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="26" description="Trolley position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_x" valueReference="27" description="Girder velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="v_y" valueReference="28" description="Trolley velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="27"/>
    </ScalarVariable>
    <ScalarVariable name="theta_x" valueReference="29" description="Rope angle in the x-z plane" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_y" valueReference="30" description="Rope angle out of the x-z plane" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x" valueReference="31" description="Rate of the rope angle theta_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y" valueReference="32" description="Rate of the rope angle theta_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="x_p" valueReference="33" description="Payload position, x: x + l_rope sin(theta_x) cos(theta_y) (+ l_rigging sin(phi_x) cos(phi_y) with rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_p" valueReference="34" description="Payload position, y: y + l_rope sin(theta_y) (+ l_rigging sin(phi_y) with rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_p" valueReference="35" description="Payload position, z: -l_rope cos(theta_x) cos(theta_y) (- l_rigging cos(phi_x) cos(phi_y) with rigging), below the suspension point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_x" valueReference="36" description="Drive force on the girder: after saturation (position, force mode) or the force that realises a_x (kinematic mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_y" valueReference="37" description="Drive force on the trolley: after saturation (position, force mode) or the force that realises a_y (kinematic mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="E" valueReference="38" description="Total mechanical energy T + V, zero potential at the suspension height; the winch adds -T_rope l_dot to dE/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="l_dot" valueReference="39" description="Rope speed, positive while the rope pays out (lengthens); the rope length is l plus its integral, within [l_min, l_max]" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="l_min" valueReference="40" description="Shortest rope hoisting may reach (&gt; 0, &lt;= l); a step that would go below it is refused" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="l_max" valueReference="41" description="Longest rope hoisting may reach (&gt;= l); a step that would go beyond it is refused" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="l_rope" valueReference="42" description="Current rope length" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="f_pendulum" valueReference="43" description="Small-swing natural frequency sqrt(g/l_rope)/(2 pi) at the current rope length, for a shaper&apos;s frequency input" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="T_rope" valueReference="44" description="Rope tension: m g for a payload hanging at rest ((m_hook + m) g with rigging), m (g - l&apos;&apos;) when paying out at acceleration l&apos;&apos;" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mode_item" valueReference="45" description="mode as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps mode; 1 position, 2 force, 3 kinematic override it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver_item" valueReference="46" description="solver as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps solver; 1 RK4, 2 DormandPrince, 3 Dop853 override it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="m_hook" valueReference="47" description="Hook block mass (&gt;= 0; &gt; 0 with rigging): a point mass at the end of the hoist rope. Without rigging it adds to the payload" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="l_rigging" valueReference="48" description="Rigging length from the hook to the payload, in [0, l_max]; 0 (default): the payload hangs on the rope (one mode), &gt; 0: hook and payload form a double pendulum (two modes)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_x" valueReference="49" description="Rigging angle in the x-z plane (theta_x without rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi_y" valueReference="50" description="Rigging angle out of the x-z plane (theta_y without rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="f_mode1" valueReference="51" description="Lower small-swing mode frequency at the current rope length, the carts held (f_pendulum without rigging), for a shaper&apos;s frequency input" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f_mode2" valueReference="52" description="Higher small-swing mode frequency at the current rope length, the carts held (0 without rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="l_ddot" valueReference="53" description="Rope acceleration, the derivative of l_dot (e.g. MotionProfile&apos;s l_ddot_ref). Model Exchange needs it, as the FMU cannot see l_dot&apos;s derivative there; in co-simulation it extrapolates l_dot over a step where the master gives l_dot no input derivative" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_phi_x" valueReference="54" description="Rate of the rigging angle phi_x (omega_x without rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="omega_phi_y" valueReference="55" description="Rate of the rigging angle phi_y (omega_y without rigging)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(v_x)" valueReference="56" description="Girder acceleration, the derivative of v_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="der(v_y)" valueReference="57" description="Trolley acceleration, the derivative of v_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_x)" valueReference="58" description="Angular acceleration of theta_x, the derivative of omega_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="32"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_y)" valueReference="59" description="Angular acceleration of theta_y, the derivative of omega_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(l_rope)" valueReference="60" description="Rate of the rope length, the derivative of l_rope: l_dot" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="43"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_phi_x)" valueReference="61" description="Angular acceleration of phi_x, the derivative of omega_phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_phi_y)" valueReference="62" description="Angular acceleration of phi_y, the derivative of omega_phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="margin_l_min" valueReference="63" description="l_rope - l_min: how far the rope may still be hauled in; the event indicator of l_min (Model Exchange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="margin_l_max" valueReference="64" description="l_max - l_rope: how far the rope may still be paid out; the event indicator of l_max (Model Exchange)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies="26"/>
      <Unknown index="27" dependencies="27"/>
      <Unknown index="28" dependencies="28"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="30"/>
      <Unknown index="31" dependencies="31"/>
      <Unknown index="32" dependencies="32"/>
      <Unknown index="33" dependencies="33"/>
      <Unknown index="34" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="35" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="36" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="37" dependencies="20 22 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="38" dependencies="21 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="39" dependencies="40 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="43" dependencies="43"/>
      <Unknown index="44" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="45" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="50" dependencies="50"/>
      <Unknown index="51" dependencies="51"/>
      <Unknown index="52" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="53" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="55" dependencies="55"/>
      <Unknown index="56" dependencies="56"/>
      <Unknown index="57" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="58" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="59" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="60" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="61" dependencies="40 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="62" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="63" dependencies="20 21 22 23 24 25 40 54 26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="64" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
      <Unknown index="65" dependencies="26 27 30 31 28 29 32 33 43 50 51 55 56"/>
    </Outputs>
    <Derivatives>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
