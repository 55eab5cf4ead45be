<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="PantographMultibody"
  instantiationToken="{38453ea5-206a-00e7-10ca-2500c5ed82fc}"
  description="Multibody pantograph: four-bar frame (rising angle) and collector head on a spring-damper, Lagrange equations with exact loop closure, RK4 sub-steps for a held contact force"
  generationTool="contactline fmi-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="PantographMultibody"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6" offset="0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="life-cycle events and informational messages"/>
    <Category name="logStatusWarning" description="calls that returned Warning"/>
    <Category name="logStatusDiscard" description="calls that returned Discard"/>
    <Category name="logStatusError" description="calls that returned Error"/>
    <Category name="logStatusFatal" description="calls that returned Fatal"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.0005"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous"/>
    <Float64 name="contact_force" valueReference="1" description="force from the wire on the collector head, positive pushing it down" causality="input" variability="continuous" unit="N" start="167.624"/>
    <Float64 name="head_position" valueReference="2" description="collector head displacement from its initial static position, up positive" causality="output" variability="continuous" initial="exact" unit="m" start="0"/>
    <Float64 name="head_velocity" valueReference="3" description="time derivative of head_position" causality="output" variability="continuous" initial="exact" unit="m/s" start="0"/>
    <Float64 name="frame_angle" valueReference="4" description="rising angle alpha of the lower arm" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="frame_position" valueReference="5" description="head joint E (top of the frame) displacement from its static position, up positive" causality="output" variability="continuous" initial="exact" unit="m" start="0"/>
    <Float64 name="lower_arm_length" valueReference="10" description="lower arm A-C, seed l1 (design value)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="5" start="1.6"/>
    <Float64 name="lower_link_length" valueReference="11" description="lower link B-D, seed l2 (design value)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="5" start="1.64"/>
    <Float64 name="upper_arm_length" valueReference="12" description="upper arm C-E, seed l3 (design value)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="5" start="1.85"/>
    <Float64 name="rod_cd_length" valueReference="13" description="rod C-D rigid with the upper arm, seed l4 (design value)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="2" start="0.3"/>
    <Float64 name="rod_cd_angle" valueReference="14" description="fixed angle from the upper arm to rod CD, seed delta (design value 36 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.6283185307179586"/>
    <Float64 name="base_horizontal_offset" valueReference="15" description="B behind A, seed lf (design value)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25"/>
    <Float64 name="base_vertical_offset" valueReference="16" description="B above A, seed le (design value)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.4"/>
    <Float64 name="lower_arm_mass" valueReference="17" description="lower arm mass, seed m1" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="200" start="21"/>
    <Float64 name="lower_arm_inertia" valueReference="18" description="lower arm inertia about its centre of mass, seed J1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="4.48"/>
    <Float64 name="lower_arm_centre_of_mass" valueReference="19" description="distance A-F to the lower arm centre of mass, seed l5" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.75"/>
    <Float64 name="lower_link_mass" valueReference="20" description="lower link mass, seed m2" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="200" start="4.5"/>
    <Float64 name="lower_link_inertia" valueReference="21" description="lower link inertia about its centre of mass, seed J2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="1.01"/>
    <Float64 name="lower_link_centre_of_mass" valueReference="22" description="distance B-G to the lower link centre of mass, seed l6" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.82"/>
    <Float64 name="upper_arm_mass" valueReference="23" description="upper arm mass with rod CD, seed m3" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="200" start="12"/>
    <Float64 name="upper_arm_inertia" valueReference="24" description="upper arm inertia about its centre of mass, seed J3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="3.42"/>
    <Float64 name="upper_arm_centre_of_mass" valueReference="25" description="distance C-P to the upper arm centre of mass, seed l7" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.75"/>
    <Float64 name="head_mass" valueReference="26" description="collector head mass, seed mh (DSA380 m1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="100" start="7.12"/>
    <Float64 name="head_stiffness" valueReference="27" description="head suspension stiffness, seed kh (DSA380 k1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.001" max="10000000" start="9430"/>
    <Float64 name="head_damping" valueReference="28" description="head suspension damping, seed ch (DSA380 c1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="0"/>
    <Float64 name="damping_a" valueReference="29" description="rotational damping of joint A, seed CA (70 N s/m at the head, DSA380 c3)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" start="380"/>
    <Float64 name="damping_b" valueReference="30" description="rotational damping of joint B, seed CB" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" start="2"/>
    <Float64 name="damping_c" valueReference="31" description="rotational damping of joint C, seed CC" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" start="2"/>
    <Float64 name="damping_d" valueReference="32" description="rotational damping of joint D, seed CD" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" start="2"/>
    <Float64 name="frame_stiffness" valueReference="33" description="equivalent roof stiffness of the frame at the working height (DSA380 k3); sets the uplift moment slope" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="0.1"/>
    <Float64 name="static_force" valueReference="34" description="static contact force at the working height without wind (70 N, China); the uplift moment M0 follows" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="70"/>
    <Float64 name="working_height" valueReference="35" description="height of the head joint E above joint A in the static position" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10" start="1.5"/>
    <Float64 name="speed" valueReference="36" description="train speed v for the aerodynamic uplift" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="km/h" min="0" start="88.88888888888889"/>
    <Float64 name="aero_quadratic" valueReference="37" description="a2 in the head uplift a2 v^2 + a1 v + a0 (0.00095 N/(km/h)^2)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" start="0.012312"/>
    <Float64 name="aero_linear" valueReference="38" description="a1 in the head uplift (0.0017 N/(km/h))" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="0.00612"/>
    <Float64 name="aero_constant" valueReference="39" description="a0 in the head uplift" causality="parameter" variability="fixed" initial="exact" unit="N" start="-0.2"/>
    <Float64 name="gravity" valueReference="40" description="gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0" start="9.81"/>
    <Float64 name="max_internal_step" valueReference="41" description="largest internal RK4 step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-7" max="0.01" start="0.0001"/>
    <Float64 name="static_contact_force" valueReference="60" description="static_force + aerodynamic uplift: the contact force that holds the pantograph at its initial position" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="uplift_moment" valueReference="61" description="static uplift moment M0 at joint A at the working height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.m"/>
    <Float64 name="uplift_moment_stiffness" valueReference="62" description="slope k_u of the uplift moment M0 - k_u (alpha - alpha_w)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.m/rad"/>
    <Float64 name="working_angle" valueReference="63" description="rising angle alpha_w at the working height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="head_lever" valueReference="64" description="Delta = dz_E/dalpha at the working height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/rad"/>
    <Float64 name="equivalent_frame_mass" valueReference="65" description="frame mass at the head joint h1/Delta^2 (lumped equivalent)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="kg"/>
    <Float64 name="equivalent_frame_stiffness" valueReference="66" description="frame roof stiffness from the linearisation (lumped equivalent)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N/m"/>
    <Float64 name="equivalent_frame_damping" valueReference="67" description="frame roof damping c_J/Delta^2 (lumped equivalent)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.s/m"/>
    <Float64 name="first_natural_frequency" valueReference="68" description="lower undamped natural frequency at the working height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="second_natural_frequency" valueReference="69" description="higher undamped natural frequency at the working height" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
  </ModelStructure>
</fmiModelDescription>
