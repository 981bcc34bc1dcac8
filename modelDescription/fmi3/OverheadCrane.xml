<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OverheadCrane" instantiationToken="{841b49ad-2d12-8285-4b70-8342acc98b69}" description="Nonlinear two-axis overhead crane (girder x, trolley y, spherical payload pendulum, optionally a hook block and rigging: two swing modes) with position, force or kinematic drive, integrated by RK4 or Dormand-Prince 5(4) or 8(5,3)" generationTool="antisway 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="OverheadCrane" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="OverheadCrane" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="rad/s (deg/s)" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <EnumerationType name="DriveMode">
      <Item name="position" value="1" description="PD position loop per axis, f = K_p (r - x) - K_d v, following x_ref and y_ref; saturated at f_max"/>
      <Item name="force" value="2" description="The inputs f_x and f_y are the drive forces; saturated at f_max"/>
      <Item name="kinematic" value="3" description="Ideal drive: the carts follow the accelerations a_x and a_y exactly; only the pendulum is integrated"/>
    </EnumerationType>
    <EnumerationType name="Solver">
      <Item name="RK4" value="1" description="Classic Runge-Kutta 4 with fixed internal step h_int, the last sub-step landing on the communication point"/>
      <Item name="DormandPrince" value="2" description="Adaptive Dormand-Prince 5(4) with error control by rtol and atol"/>
      <Item name="Dop853" value="3" description="Adaptive Dormand-Prince 8(5,3) with error control by rtol and atol: about half the evaluations of DormandPrince at tight tolerances; while the inputs stay the same, DormandPrince steps past the communication points"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusDiscard" description="Steps that could not be completed (fmi3Discard)"/>
    <Category name="logStatusError" description="Errors: refused values, illegal call sequences, failed checks"/>
    <Category name="logStatusFatal" description="Fatal errors: an internal failure of the FMU"/>
    <Category name="logCalls" description="Debug trace of every fmi3 function call"/>
    <Category name="logEvents" description="Model Exchange: why the FMU asks to end the simulation (terminateSimulation)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="65" description="Simulation time" causality="independent" variability="continuous"/>
    <Enumeration name="mode" valueReference="0" description="Drive mode: position (PD loop on x_ref, y_ref), force (f_x, f_y) or kinematic (a_x, a_y)" causality="parameter" variability="fixed" initial="exact" declaredType="DriveMode" start="1"/>
    <Float64 name="M_x" valueReference="1" description="Mass moving along x (girder), payload excluded (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="10000"/>
    <Float64 name="M_y" valueReference="2" description="Mass moving along y (trolley), payload excluded (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="2000"/>
    <Float64 name="m" valueReference="3" description="Payload mass, a point mass (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="7000"/>
    <Float64 name="l" valueReference="4" description="Initial rope length, rigid and massless, in [l_min, l_max]; hoisting (l_dot) changes it" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="2.5"/>
    <Float64 name="g" valueReference="5" description="Gravitational acceleration (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" start="9.81"/>
    <Float64 name="K_p_x" valueReference="6" description="Position gain of the x drive (&gt;= 0); default (M_x + m) w_c^2 with w_c = 5 sqrt(g/l)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="1667700"/>
    <Float64 name="K_d_x" valueReference="7" description="Velocity gain of the x drive (&gt;= 0); default 2 0.7 (M_x + m) w_c" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="235728.157"/>
    <Float64 name="K_p_y" valueReference="8" description="Position gain of the y drive (&gt;= 0); default (M_y + m) w_c^2 with w_c = 5 sqrt(g/l)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" min="0" start="882900"/>
    <Float64 name="K_d_y" valueReference="9" description="Velocity gain of the y drive (&gt;= 0); default 2 0.7 (M_y + m) w_c" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" min="0" start="124797.2596"/>
    <Float64 name="f_max" valueReference="10" description="Limit on the magnitude of each axis&apos; drive force in position and force mode; 0 means no limit" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0" start="0"/>
    <Float64 name="x_0" valueReference="11" description="Initial girder position (at rest)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="y_0" valueReference="12" description="Initial trolley position (at rest)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="theta_x_0" valueReference="13" description="Initial rope angle in the x-z plane, in (-90, 90) deg (zero rate)" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="theta_y_0" valueReference="14" description="Initial rope angle out of the x-z plane, in (-90, 90) deg (zero rate)" causality="parameter" variability="fixed" initial="exact" declaredType="rad (deg)" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Enumeration name="solver" valueReference="15" description="Integrator: RK4 (fixed step h_int), DormandPrince or Dop853 (adaptive, rtol and atol)" causality="parameter" variability="fixed" initial="exact" declaredType="Solver" start="3"/>
    <Float64 name="h_int" valueReference="16" description="Internal step of RK4 (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="0.001"/>
    <Float64 name="rtol" valueReference="17" description="Relative tolerance of DormandPrince and Dop853 (&gt; 0)" causality="parameter" variability="fixed" initial="exact" min="0" start="0.00000001"/>
    <Float64 name="atol" valueReference="18" description="Absolute tolerance of DormandPrince and Dop853, in the SI unit of each state (&gt; 0)" causality="parameter" variability="fixed" initial="exact" min="0" start="0.0000000001"/>
    <Float64 name="x_ref" valueReference="19" description="Girder position reference (position mode)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="y_ref" valueReference="20" description="Trolley position reference (position mode)" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="f_x" valueReference="21" description="Girder drive force (force mode)" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="f_y" valueReference="22" description="Trolley drive force (force mode)" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="a_x" valueReference="23" description="Girder acceleration (kinematic mode)" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="a_y" valueReference="24" description="Trolley acceleration (kinematic mode)" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="x" valueReference="25" description="Girder position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="y" valueReference="26" description="Trolley position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v_x" valueReference="27" description="Girder velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s" derivative="25"/>
    <Float64 name="v_y" valueReference="28" description="Trolley velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s" derivative="26"/>
    <Float64 name="theta_x" valueReference="29" description="Rope angle in the x-z plane" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="theta_y" valueReference="30" description="Rope angle out of the x-z plane" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="omega_x" valueReference="31" description="Rate of the rope angle theta_x" causality="output" variability="continuous" initial="calculated" declaredType="rad/s (deg/s)" derivative="29"/>
    <Float64 name="omega_y" valueReference="32" description="Rate of the rope angle theta_y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s (deg/s)" derivative="30"/>
    <Float64 name="x_p" valueReference="33" description="Payload position, x: x + l_rope sin(theta_x) cos(theta_y) (+ l_rigging sin(phi_x) cos(phi_y) with rigging)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="y_p" valueReference="34" description="Payload position, y: y + l_rope sin(theta_y) (+ l_rigging sin(phi_y) with rigging)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="z_p" valueReference="35" description="Payload position, z: -l_rope cos(theta_x) cos(theta_y) (- l_rigging cos(phi_x) cos(phi_y) with rigging), below the suspension point" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="F_x" valueReference="36" description="Drive force on the girder: after saturation (position, force mode) or the force that realises a_x (kinematic mode)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F_y" valueReference="37" description="Drive force on the trolley: after saturation (position, force mode) or the force that realises a_y (kinematic mode)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="E" valueReference="38" description="Total mechanical energy T + V, zero potential at the suspension height; the winch adds -T_rope l_dot to dE/dt" causality="output" variability="continuous" initial="calculated" declaredType="J"/>
    <Float64 name="l_dot" valueReference="39" description="Rope speed, positive while the rope pays out (lengthens); the rope length is l plus its integral, within [l_min, l_max]" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="l_min" valueReference="40" description="Shortest rope hoisting may reach (&gt; 0, &lt;= l); a step that would go below it is refused" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0.5"/>
    <Float64 name="l_max" valueReference="41" description="Longest rope hoisting may reach (&gt;= l); a step that would go beyond it is refused" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="20"/>
    <Float64 name="l_rope" valueReference="42" description="Current rope length" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="f_pendulum" valueReference="43" description="Small-swing natural frequency sqrt(g/l_rope)/(2 pi) at the current rope length, for a shaper&apos;s frequency input" causality="output" variability="continuous" initial="calculated" declaredType="Hz"/>
    <Float64 name="T_rope" valueReference="44" description="Rope tension: m g for a payload hanging at rest ((m_hook + m) g with rigging), m (g - l&apos;&apos;) when paying out at acceleration l&apos;&apos;" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Int32 name="mode_item" valueReference="45" description="mode as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps mode; 1 position, 2 force, 3 kinematic override it" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
    <Int32 name="solver_item" valueReference="46" description="solver as an Integer, for importers that cannot set Enumeration variables (OSP libcosim, ecos): 0 (default) keeps solver; 1 RK4, 2 DormandPrince, 3 Dop853 override it" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="0"/>
    <Float64 name="m_hook" valueReference="47" description="Hook block mass (&gt;= 0; &gt; 0 with rigging): a point mass at the end of the hoist rope. Without rigging it adds to the payload" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0" start="0"/>
    <Float64 name="l_rigging" valueReference="48" description="Rigging length from the hook to the payload, in [0, l_max]; 0 (default): the payload hangs on the rope (one mode), &gt; 0: hook and payload form a double pendulum (two modes)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0" start="0"/>
    <Float64 name="phi_x" valueReference="49" description="Rigging angle in the x-z plane (theta_x without rigging)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="phi_y" valueReference="50" description="Rigging angle out of the x-z plane (theta_y without rigging)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="f_mode1" valueReference="51" description="Lower small-swing mode frequency at the current rope length, the carts held (f_pendulum without rigging), for a shaper&apos;s frequency input" causality="output" variability="continuous" initial="calculated" declaredType="Hz"/>
    <Float64 name="f_mode2" valueReference="52" description="Higher small-swing mode frequency at the current rope length, the carts held (0 without rigging)" causality="output" variability="continuous" initial="calculated" declaredType="Hz"/>
    <Float64 name="l_ddot" valueReference="53" description="Rope acceleration, the derivative of l_dot (e.g. MotionProfile&apos;s l_ddot_ref). Model Exchange needs it, as the FMU cannot see l_dot&apos;s derivative there; in co-simulation it extrapolates l_dot over a step where the master gives l_dot no input derivative" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="omega_phi_x" valueReference="54" description="Rate of the rigging angle phi_x (omega_x without rigging)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s (deg/s)" derivative="49"/>
    <Float64 name="omega_phi_y" valueReference="55" description="Rate of the rigging angle phi_y (omega_y without rigging)" causality="output" variability="continuous" initial="calculated" declaredType="rad/s (deg/s)" derivative="50"/>
    <Float64 name="der(v_x)" valueReference="56" description="Girder acceleration, the derivative of v_x" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="27"/>
    <Float64 name="der(v_y)" valueReference="57" description="Trolley acceleration, the derivative of v_y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="28"/>
    <Float64 name="der(omega_x)" valueReference="58" description="Angular acceleration of theta_x, the derivative of omega_x" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="31"/>
    <Float64 name="der(omega_y)" valueReference="59" description="Angular acceleration of theta_y, the derivative of omega_y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="32"/>
    <Float64 name="der(l_rope)" valueReference="60" description="Rate of the rope length, the derivative of l_rope: l_dot" causality="output" variability="continuous" initial="calculated" declaredType="m/s" derivative="42"/>
    <Float64 name="der(omega_phi_x)" valueReference="61" description="Angular acceleration of phi_x, the derivative of omega_phi_x" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="54"/>
    <Float64 name="der(omega_phi_y)" valueReference="62" description="Angular acceleration of phi_y, the derivative of omega_phi_y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="55"/>
    <Float64 name="margin_l_min" valueReference="63" description="l_rope - l_min: how far the rope may still be hauled in; the event indicator of l_min (Model Exchange)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="margin_l_max" valueReference="64" description="l_max - l_rope: how far the rope may still be paid out; the event indicator of l_max (Model Exchange)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="25" dependencies="25"/>
    <Output valueReference="26" dependencies="26"/>
    <Output valueReference="27" dependencies="27"/>
    <Output valueReference="28" dependencies="28"/>
    <Output valueReference="29" dependencies="29"/>
    <Output valueReference="30" dependencies="30"/>
    <Output valueReference="31" dependencies="31"/>
    <Output valueReference="32" dependencies="32"/>
    <Output valueReference="33" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="34" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="35" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="36" dependencies="19 21 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="37" dependencies="20 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="38" dependencies="39 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="42" dependencies="42"/>
    <Output valueReference="43" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="44" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="49" dependencies="49"/>
    <Output valueReference="50" dependencies="50"/>
    <Output valueReference="51" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="52" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="54" dependencies="54"/>
    <Output valueReference="55" dependencies="55"/>
    <Output valueReference="56" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="57" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="58" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="59" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="60" dependencies="39 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="61" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="62" dependencies="19 20 21 22 23 24 39 53 25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="63" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <Output valueReference="64" dependencies="25 26 29 30 27 28 31 32 42 49 50 54 55"/>
    <ContinuousStateDerivative valueReference="27"/>
    <ContinuousStateDerivative valueReference="28"/>
    <ContinuousStateDerivative valueReference="31"/>
    <ContinuousStateDerivative valueReference="32"/>
    <ContinuousStateDerivative valueReference="56"/>
    <ContinuousStateDerivative valueReference="57"/>
    <ContinuousStateDerivative valueReference="58"/>
    <ContinuousStateDerivative valueReference="59"/>
    <ContinuousStateDerivative valueReference="60"/>
    <ContinuousStateDerivative valueReference="54"/>
    <ContinuousStateDerivative valueReference="55"/>
    <ContinuousStateDerivative valueReference="61"/>
    <ContinuousStateDerivative valueReference="62"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <EventIndicator valueReference="63"/>
    <EventIndicator valueReference="64"/>
  </ModelStructure>
</fmiModelDescription>
