<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Catenary"
  instantiationToken="{997d03b7-768b-799e-de50-11085f5bfd43}"
  description="ANCF catenary (fully nonlinear, or linearised about its static equilibrium) with moving penalty contact for up to 4 pantographs"
  generationTool="contactline fmi-export 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Catenary"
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.0005"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous"/>
    <Float64 name="speed" valueReference="1" description="train speed, &gt; 0 and below the contact-wire wave speed" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="km/h" min="2.2250738585072014e-308" start="88.88888888888889"/>
    <Int32 name="pantograph_count" valueReference="2" description="number of pantographs in use (pantograph[1] leads)" causality="parameter" variability="fixed" initial="exact" min="1" max="4" start="1"/>
    <Float64 name="contact_stiffness" valueReference="3" description="penalty contact stiffness (50 kN/m recalled for the benchmark; the seed uses 200 kN/m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="1" start="50000"/>
    <String name="line" valueReference="4" description="line: a built-in name (en50318, single-wire) or a path to a line TOML file" causality="parameter" variability="fixed" initial="exact">
      <Start value="en50318"/>
    </String>
    <Float64 name="contact_wire_tension" valueReference="5" description="contact-wire tension override, 0 = the line file's value" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="0"/>
    <Float64 name="messenger_wire_tension" valueReference="6" description="messenger-wire tension override, 0 = the line file's value" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="0"/>
    <Float64 name="rayleigh_alpha" valueReference="7" description="mass-proportional Rayleigh damping (0.0125 1/s: benchmark value as recalled, unverified)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" start="0.0125"/>
    <Float64 name="rayleigh_beta" valueReference="8" description="stiffness-proportional Rayleigh damping (1e-4 s: benchmark value as recalled, unverified)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.0001"/>
    <Float64 name="time_step" valueReference="9" description="internal time step; the communication step must be a whole multiple of it" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.002" start="0.0005"/>
    <Int32 name="support_count" valueReference="10" description="number of supports of the line (support[j] outputs beyond it are 0)" causality="output" variability="discrete" initial="calculated"/>
    <String name="model" valueReference="11" description="catenary model: nonlinear (default: the full ANCF model, Newton every step, the reference), linearised (constant matrices about the static equilibrium, contacts and slack droppers as local corrections) or split (the nonlinear model through the linearised matrices: the nonlinear remainder as a predictor and one corrector a step, the contact-wire elements at a collector and the nearby steady arms exact); their accuracy against nonlinear is in the readme" causality="parameter" variability="fixed" initial="exact">
      <Start value="nonlinear"/>
    </String>
    <Float64 name="newton_relative_tolerance" valueReference="12" description="relative residual tolerance of the nonlinear model's Newton iteration, times the largest inertia, damping or net force (1e-8 for a tight reference); unused by the linearised model" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.001"/>
    <Float64 name="pantograph[1].offset" valueReference="100" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="pantograph[1].static_force" valueReference="101" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="169"/>
    <Float64 name="pantograph[1].head_position" valueReference="102" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pantograph[1].head_velocity" valueReference="103" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="pantograph[1].contact_force" valueReference="104" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="pantograph[1].wire_height" valueReference="105" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[1].x" valueReference="106" description="design x of the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[2].offset" valueReference="110" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="pantograph[2].static_force" valueReference="111" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="169"/>
    <Float64 name="pantograph[2].head_position" valueReference="112" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pantograph[2].head_velocity" valueReference="113" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="pantograph[2].contact_force" valueReference="114" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="pantograph[2].wire_height" valueReference="115" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[2].x" valueReference="116" description="design x of the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[3].offset" valueReference="120" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="pantograph[3].static_force" valueReference="121" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="169"/>
    <Float64 name="pantograph[3].head_position" valueReference="122" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pantograph[3].head_velocity" valueReference="123" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="pantograph[3].contact_force" valueReference="124" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="pantograph[3].wire_height" valueReference="125" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[3].x" valueReference="126" description="design x of the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[4].offset" valueReference="130" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="pantograph[4].static_force" valueReference="131" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" start="169"/>
    <Float64 name="pantograph[4].head_position" valueReference="132" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="pantograph[4].head_velocity" valueReference="133" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="pantograph[4].contact_force" valueReference="134" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="pantograph[4].wire_height" valueReference="135" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pantograph[4].x" valueReference="136" description="design x of the contact point" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[1].x" valueReference="1000" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[1].uplift" valueReference="1001" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[2].x" valueReference="1002" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[2].uplift" valueReference="1003" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[3].x" valueReference="1004" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[3].uplift" valueReference="1005" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[4].x" valueReference="1006" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[4].uplift" valueReference="1007" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[5].x" valueReference="1008" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[5].uplift" valueReference="1009" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[6].x" valueReference="1010" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[6].uplift" valueReference="1011" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[7].x" valueReference="1012" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[7].uplift" valueReference="1013" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[8].x" valueReference="1014" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[8].uplift" valueReference="1015" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[9].x" valueReference="1016" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[9].uplift" valueReference="1017" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[10].x" valueReference="1018" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[10].uplift" valueReference="1019" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[11].x" valueReference="1020" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[11].uplift" valueReference="1021" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[12].x" valueReference="1022" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[12].uplift" valueReference="1023" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[13].x" valueReference="1024" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[13].uplift" valueReference="1025" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[14].x" valueReference="1026" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[14].uplift" valueReference="1027" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[15].x" valueReference="1028" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[15].uplift" valueReference="1029" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[16].x" valueReference="1030" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[16].uplift" valueReference="1031" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[17].x" valueReference="1032" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[17].uplift" valueReference="1033" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[18].x" valueReference="1034" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[18].uplift" valueReference="1035" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[19].x" valueReference="1036" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[19].uplift" valueReference="1037" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[20].x" valueReference="1038" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[20].uplift" valueReference="1039" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[21].x" valueReference="1040" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[21].uplift" valueReference="1041" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[22].x" valueReference="1042" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[22].uplift" valueReference="1043" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[23].x" valueReference="1044" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[23].uplift" valueReference="1045" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[24].x" valueReference="1046" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[24].uplift" valueReference="1047" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[25].x" valueReference="1048" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[25].uplift" valueReference="1049" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[26].x" valueReference="1050" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[26].uplift" valueReference="1051" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[27].x" valueReference="1052" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[27].uplift" valueReference="1053" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[28].x" valueReference="1054" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[28].uplift" valueReference="1055" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[29].x" valueReference="1056" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[29].uplift" valueReference="1057" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[30].x" valueReference="1058" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[30].uplift" valueReference="1059" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[31].x" valueReference="1060" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[31].uplift" valueReference="1061" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[32].x" valueReference="1062" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[32].uplift" valueReference="1063" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[33].x" valueReference="1064" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[33].uplift" valueReference="1065" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[34].x" valueReference="1066" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[34].uplift" valueReference="1067" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[35].x" valueReference="1068" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[35].uplift" valueReference="1069" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[36].x" valueReference="1070" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[36].uplift" valueReference="1071" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[37].x" valueReference="1072" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[37].uplift" valueReference="1073" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[38].x" valueReference="1074" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[38].uplift" valueReference="1075" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[39].x" valueReference="1076" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[39].uplift" valueReference="1077" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[40].x" valueReference="1078" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[40].uplift" valueReference="1079" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[41].x" valueReference="1080" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[41].uplift" valueReference="1081" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[42].x" valueReference="1082" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[42].uplift" valueReference="1083" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[43].x" valueReference="1084" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[43].uplift" valueReference="1085" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[44].x" valueReference="1086" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[44].uplift" valueReference="1087" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[45].x" valueReference="1088" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[45].uplift" valueReference="1089" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[46].x" valueReference="1090" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[46].uplift" valueReference="1091" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[47].x" valueReference="1092" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[47].uplift" valueReference="1093" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[48].x" valueReference="1094" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[48].uplift" valueReference="1095" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[49].x" valueReference="1096" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[49].uplift" valueReference="1097" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[50].x" valueReference="1098" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[50].uplift" valueReference="1099" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[51].x" valueReference="1100" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[51].uplift" valueReference="1101" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[52].x" valueReference="1102" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[52].uplift" valueReference="1103" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[53].x" valueReference="1104" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[53].uplift" valueReference="1105" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[54].x" valueReference="1106" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[54].uplift" valueReference="1107" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[55].x" valueReference="1108" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[55].uplift" valueReference="1109" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[56].x" valueReference="1110" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[56].uplift" valueReference="1111" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[57].x" valueReference="1112" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[57].uplift" valueReference="1113" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[58].x" valueReference="1114" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[58].uplift" valueReference="1115" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[59].x" valueReference="1116" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[59].uplift" valueReference="1117" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[60].x" valueReference="1118" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[60].uplift" valueReference="1119" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[61].x" valueReference="1120" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[61].uplift" valueReference="1121" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[62].x" valueReference="1122" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[62].uplift" valueReference="1123" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[63].x" valueReference="1124" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[63].uplift" valueReference="1125" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[64].x" valueReference="1126" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="support[64].uplift" valueReference="1127" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="1000" dependencies=""/>
    <Output valueReference="1001" dependencies=""/>
    <Output valueReference="1002" dependencies=""/>
    <Output valueReference="1003" dependencies=""/>
    <Output valueReference="1004" dependencies=""/>
    <Output valueReference="1005" dependencies=""/>
    <Output valueReference="1006" dependencies=""/>
    <Output valueReference="1007" dependencies=""/>
    <Output valueReference="1008" dependencies=""/>
    <Output valueReference="1009" dependencies=""/>
    <Output valueReference="1010" dependencies=""/>
    <Output valueReference="1011" dependencies=""/>
    <Output valueReference="1012" dependencies=""/>
    <Output valueReference="1013" dependencies=""/>
    <Output valueReference="1014" dependencies=""/>
    <Output valueReference="1015" dependencies=""/>
    <Output valueReference="1016" dependencies=""/>
    <Output valueReference="1017" dependencies=""/>
    <Output valueReference="1018" dependencies=""/>
    <Output valueReference="1019" dependencies=""/>
    <Output valueReference="1020" dependencies=""/>
    <Output valueReference="1021" dependencies=""/>
    <Output valueReference="1022" dependencies=""/>
    <Output valueReference="1023" dependencies=""/>
    <Output valueReference="1024" dependencies=""/>
    <Output valueReference="1025" dependencies=""/>
    <Output valueReference="1026" dependencies=""/>
    <Output valueReference="1027" dependencies=""/>
    <Output valueReference="1028" dependencies=""/>
    <Output valueReference="1029" dependencies=""/>
    <Output valueReference="1030" dependencies=""/>
    <Output valueReference="1031" dependencies=""/>
    <Output valueReference="1032" dependencies=""/>
    <Output valueReference="1033" dependencies=""/>
    <Output valueReference="1034" dependencies=""/>
    <Output valueReference="1035" dependencies=""/>
    <Output valueReference="1036" dependencies=""/>
    <Output valueReference="1037" dependencies=""/>
    <Output valueReference="1038" dependencies=""/>
    <Output valueReference="1039" dependencies=""/>
    <Output valueReference="1040" dependencies=""/>
    <Output valueReference="1041" dependencies=""/>
    <Output valueReference="1042" dependencies=""/>
    <Output valueReference="1043" dependencies=""/>
    <Output valueReference="1044" dependencies=""/>
    <Output valueReference="1045" dependencies=""/>
    <Output valueReference="1046" dependencies=""/>
    <Output valueReference="1047" dependencies=""/>
    <Output valueReference="1048" dependencies=""/>
    <Output valueReference="1049" dependencies=""/>
    <Output valueReference="1050" dependencies=""/>
    <Output valueReference="1051" dependencies=""/>
    <Output valueReference="1052" dependencies=""/>
    <Output valueReference="1053" dependencies=""/>
    <Output valueReference="1054" dependencies=""/>
    <Output valueReference="1055" dependencies=""/>
    <Output valueReference="1056" dependencies=""/>
    <Output valueReference="1057" dependencies=""/>
    <Output valueReference="1058" dependencies=""/>
    <Output valueReference="1059" dependencies=""/>
    <Output valueReference="1060" dependencies=""/>
    <Output valueReference="1061" dependencies=""/>
    <Output valueReference="1062" dependencies=""/>
    <Output valueReference="1063" dependencies=""/>
    <Output valueReference="1064" dependencies=""/>
    <Output valueReference="1065" dependencies=""/>
    <Output valueReference="1066" dependencies=""/>
    <Output valueReference="1067" dependencies=""/>
    <Output valueReference="1068" dependencies=""/>
    <Output valueReference="1069" dependencies=""/>
    <Output valueReference="1070" dependencies=""/>
    <Output valueReference="1071" dependencies=""/>
    <Output valueReference="1072" dependencies=""/>
    <Output valueReference="1073" dependencies=""/>
    <Output valueReference="1074" dependencies=""/>
    <Output valueReference="1075" dependencies=""/>
    <Output valueReference="1076" dependencies=""/>
    <Output valueReference="1077" dependencies=""/>
    <Output valueReference="1078" dependencies=""/>
    <Output valueReference="1079" dependencies=""/>
    <Output valueReference="1080" dependencies=""/>
    <Output valueReference="1081" dependencies=""/>
    <Output valueReference="1082" dependencies=""/>
    <Output valueReference="1083" dependencies=""/>
    <Output valueReference="1084" dependencies=""/>
    <Output valueReference="1085" dependencies=""/>
    <Output valueReference="1086" dependencies=""/>
    <Output valueReference="1087" dependencies=""/>
    <Output valueReference="1088" dependencies=""/>
    <Output valueReference="1089" dependencies=""/>
    <Output valueReference="1090" dependencies=""/>
    <Output valueReference="1091" dependencies=""/>
    <Output valueReference="1092" dependencies=""/>
    <Output valueReference="1093" dependencies=""/>
    <Output valueReference="1094" dependencies=""/>
    <Output valueReference="1095" dependencies=""/>
    <Output valueReference="1096" dependencies=""/>
    <Output valueReference="1097" dependencies=""/>
    <Output valueReference="1098" dependencies=""/>
    <Output valueReference="1099" dependencies=""/>
    <Output valueReference="1100" dependencies=""/>
    <Output valueReference="1101" dependencies=""/>
    <Output valueReference="1102" dependencies=""/>
    <Output valueReference="1103" dependencies=""/>
    <Output valueReference="1104" dependencies=""/>
    <Output valueReference="1105" dependencies=""/>
    <Output valueReference="1106" dependencies=""/>
    <Output valueReference="1107" dependencies=""/>
    <Output valueReference="1108" dependencies=""/>
    <Output valueReference="1109" dependencies=""/>
    <Output valueReference="1110" dependencies=""/>
    <Output valueReference="1111" dependencies=""/>
    <Output valueReference="1112" dependencies=""/>
    <Output valueReference="1113" dependencies=""/>
    <Output valueReference="1114" dependencies=""/>
    <Output valueReference="1115" dependencies=""/>
    <Output valueReference="1116" dependencies=""/>
    <Output valueReference="1117" dependencies=""/>
    <Output valueReference="1118" dependencies=""/>
    <Output valueReference="1119" dependencies=""/>
    <Output valueReference="1120" dependencies=""/>
    <Output valueReference="1121" dependencies=""/>
    <Output valueReference="1122" dependencies=""/>
    <Output valueReference="1123" dependencies=""/>
    <Output valueReference="1124" dependencies=""/>
    <Output valueReference="1125" dependencies=""/>
    <Output valueReference="1126" dependencies=""/>
    <Output valueReference="1127" dependencies=""/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="1000"/>
    <InitialUnknown valueReference="1001"/>
    <InitialUnknown valueReference="1002"/>
    <InitialUnknown valueReference="1003"/>
    <InitialUnknown valueReference="1004"/>
    <InitialUnknown valueReference="1005"/>
    <InitialUnknown valueReference="1006"/>
    <InitialUnknown valueReference="1007"/>
    <InitialUnknown valueReference="1008"/>
    <InitialUnknown valueReference="1009"/>
    <InitialUnknown valueReference="1010"/>
    <InitialUnknown valueReference="1011"/>
    <InitialUnknown valueReference="1012"/>
    <InitialUnknown valueReference="1013"/>
    <InitialUnknown valueReference="1014"/>
    <InitialUnknown valueReference="1015"/>
    <InitialUnknown valueReference="1016"/>
    <InitialUnknown valueReference="1017"/>
    <InitialUnknown valueReference="1018"/>
    <InitialUnknown valueReference="1019"/>
    <InitialUnknown valueReference="1020"/>
    <InitialUnknown valueReference="1021"/>
    <InitialUnknown valueReference="1022"/>
    <InitialUnknown valueReference="1023"/>
    <InitialUnknown valueReference="1024"/>
    <InitialUnknown valueReference="1025"/>
    <InitialUnknown valueReference="1026"/>
    <InitialUnknown valueReference="1027"/>
    <InitialUnknown valueReference="1028"/>
    <InitialUnknown valueReference="1029"/>
    <InitialUnknown valueReference="1030"/>
    <InitialUnknown valueReference="1031"/>
    <InitialUnknown valueReference="1032"/>
    <InitialUnknown valueReference="1033"/>
    <InitialUnknown valueReference="1034"/>
    <InitialUnknown valueReference="1035"/>
    <InitialUnknown valueReference="1036"/>
    <InitialUnknown valueReference="1037"/>
    <InitialUnknown valueReference="1038"/>
    <InitialUnknown valueReference="1039"/>
    <InitialUnknown valueReference="1040"/>
    <InitialUnknown valueReference="1041"/>
    <InitialUnknown valueReference="1042"/>
    <InitialUnknown valueReference="1043"/>
    <InitialUnknown valueReference="1044"/>
    <InitialUnknown valueReference="1045"/>
    <InitialUnknown valueReference="1046"/>
    <InitialUnknown valueReference="1047"/>
    <InitialUnknown valueReference="1048"/>
    <InitialUnknown valueReference="1049"/>
    <InitialUnknown valueReference="1050"/>
    <InitialUnknown valueReference="1051"/>
    <InitialUnknown valueReference="1052"/>
    <InitialUnknown valueReference="1053"/>
    <InitialUnknown valueReference="1054"/>
    <InitialUnknown valueReference="1055"/>
    <InitialUnknown valueReference="1056"/>
    <InitialUnknown valueReference="1057"/>
    <InitialUnknown valueReference="1058"/>
    <InitialUnknown valueReference="1059"/>
    <InitialUnknown valueReference="1060"/>
    <InitialUnknown valueReference="1061"/>
    <InitialUnknown valueReference="1062"/>
    <InitialUnknown valueReference="1063"/>
    <InitialUnknown valueReference="1064"/>
    <InitialUnknown valueReference="1065"/>
    <InitialUnknown valueReference="1066"/>
    <InitialUnknown valueReference="1067"/>
    <InitialUnknown valueReference="1068"/>
    <InitialUnknown valueReference="1069"/>
    <InitialUnknown valueReference="1070"/>
    <InitialUnknown valueReference="1071"/>
    <InitialUnknown valueReference="1072"/>
    <InitialUnknown valueReference="1073"/>
    <InitialUnknown valueReference="1074"/>
    <InitialUnknown valueReference="1075"/>
    <InitialUnknown valueReference="1076"/>
    <InitialUnknown valueReference="1077"/>
    <InitialUnknown valueReference="1078"/>
    <InitialUnknown valueReference="1079"/>
    <InitialUnknown valueReference="1080"/>
    <InitialUnknown valueReference="1081"/>
    <InitialUnknown valueReference="1082"/>
    <InitialUnknown valueReference="1083"/>
    <InitialUnknown valueReference="1084"/>
    <InitialUnknown valueReference="1085"/>
    <InitialUnknown valueReference="1086"/>
    <InitialUnknown valueReference="1087"/>
    <InitialUnknown valueReference="1088"/>
    <InitialUnknown valueReference="1089"/>
    <InitialUnknown valueReference="1090"/>
    <InitialUnknown valueReference="1091"/>
    <InitialUnknown valueReference="1092"/>
    <InitialUnknown valueReference="1093"/>
    <InitialUnknown valueReference="1094"/>
    <InitialUnknown valueReference="1095"/>
    <InitialUnknown valueReference="1096"/>
    <InitialUnknown valueReference="1097"/>
    <InitialUnknown valueReference="1098"/>
    <InitialUnknown valueReference="1099"/>
    <InitialUnknown valueReference="1100"/>
    <InitialUnknown valueReference="1101"/>
    <InitialUnknown valueReference="1102"/>
    <InitialUnknown valueReference="1103"/>
    <InitialUnknown valueReference="1104"/>
    <InitialUnknown valueReference="1105"/>
    <InitialUnknown valueReference="1106"/>
    <InitialUnknown valueReference="1107"/>
    <InitialUnknown valueReference="1108"/>
    <InitialUnknown valueReference="1109"/>
    <InitialUnknown valueReference="1110"/>
    <InitialUnknown valueReference="1111"/>
    <InitialUnknown valueReference="1112"/>
    <InitialUnknown valueReference="1113"/>
    <InitialUnknown valueReference="1114"/>
    <InitialUnknown valueReference="1115"/>
    <InitialUnknown valueReference="1116"/>
    <InitialUnknown valueReference="1117"/>
    <InitialUnknown valueReference="1118"/>
    <InitialUnknown valueReference="1119"/>
    <InitialUnknown valueReference="1120"/>
    <InitialUnknown valueReference="1121"/>
    <InitialUnknown valueReference="1122"/>
    <InitialUnknown valueReference="1123"/>
    <InitialUnknown valueReference="1124"/>
    <InitialUnknown valueReference="1125"/>
    <InitialUnknown valueReference="1126"/>
    <InitialUnknown valueReference="1127"/>
  </ModelStructure>
</fmiModelDescription>
