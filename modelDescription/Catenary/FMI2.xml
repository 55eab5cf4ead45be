<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Catenary"
  guid="{61c4ae98-3df8-e809-2eea-9e196912f738}"
  description="ANCF catenary (linearised about its static equilibrium, or fully nonlinear) with moving penalty contact for up to 4 pantographs"
  generationTool="contactline fmi-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Catenary"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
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
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="speed" valueReference="1" description="train speed, below the contact-wire wave speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" start="88.88888888888889"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="pantograph_count" valueReference="2" description="number of pantographs in use (pantograph[1] leads)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="contact_stiffness" valueReference="3" description="penalty contact stiffness (50 kN/m recalled for the benchmark; the seed uses 200 kN/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" start="50000"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="line" valueReference="4" description="line: a built-in name (en50318, single-wire) or a path to a line TOML file" causality="parameter" variability="fixed" initial="exact">
      <String start="en50318"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="contact_wire_tension" valueReference="5" description="contact-wire tension override, 0 = the line file's value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="messenger_wire_tension" valueReference="6" description="messenger-wire tension override, 0 = the line file's value" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="rayleigh_alpha" valueReference="7" description="mass-proportional Rayleigh damping (0.0125 1/s: benchmark value as recalled, unverified)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="rayleigh_beta" valueReference="8" description="stiffness-proportional Rayleigh damping (1e-4 s: benchmark value as recalled, unverified)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="time_step" valueReference="9" description="internal time step; the communication step must be a whole multiple of it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.0005"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="support_count" valueReference="10" description="number of supports of the line (support[j] outputs beyond it are 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="model" valueReference="11" description="catenary model: linearised (default: constant matrices about the static equilibrium, contacts and slack droppers as local corrections; within 0.5 % of the nonlinear statistics on EN 50318) or nonlinear (full ANCF model, Newton every step: the reference)" causality="parameter" variability="fixed" initial="exact">
      <String start="linearised"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="newton_relative_tolerance" valueReference="12" description="relative residual tolerance of the nonlinear model's Newton iteration, times the largest inertia, damping or net force (1e-8 for a tight reference); unused by the linearised model" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="pantograph[1].offset" valueReference="100" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="pantograph[1].static_force" valueReference="101" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="169"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="pantograph[1].head_position" valueReference="102" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="pantograph[1].head_velocity" valueReference="103" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pantograph[1].contact_force" valueReference="104" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="pantograph[1].wire_height" valueReference="105" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="pantograph[1].x" valueReference="106" description="design x of the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="pantograph[2].offset" valueReference="110" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="pantograph[2].static_force" valueReference="111" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="169"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="pantograph[2].head_position" valueReference="112" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="pantograph[2].head_velocity" valueReference="113" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="pantograph[2].contact_force" valueReference="114" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="pantograph[2].wire_height" valueReference="115" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="pantograph[2].x" valueReference="116" description="design x of the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="pantograph[3].offset" valueReference="120" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="pantograph[3].static_force" valueReference="121" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="169"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="pantograph[3].head_position" valueReference="122" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="pantograph[3].head_velocity" valueReference="123" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="pantograph[3].contact_force" valueReference="124" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="pantograph[3].wire_height" valueReference="125" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="pantograph[3].x" valueReference="126" description="design x of the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="pantograph[4].offset" valueReference="130" description="absolute track x of this pantograph's contact point at the start time, on the contact wire; pantograph[1] leads, so each next pantograph has a smaller x (200 m spacing: 200, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="pantograph[4].static_force" valueReference="131" description="static contact force: the catenary starts in equilibrium under it (match the pantograph)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="169"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="pantograph[4].head_position" valueReference="132" description="collector head displacement from its initial static position, up positive" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="pantograph[4].head_velocity" valueReference="133" description="collector head velocity (extrapolation inside the step)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="pantograph[4].contact_force" valueReference="134" description="penalty contact force, positive when the wire pushes the collector down" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="pantograph[4].wire_height" valueReference="135" description="contact-wire height at the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="pantograph[4].x" valueReference="136" description="design x of the contact point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="support[1].x" valueReference="1000" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="support[1].uplift" valueReference="1001" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="support[2].x" valueReference="1002" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="support[2].uplift" valueReference="1003" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="support[3].x" valueReference="1004" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="support[3].uplift" valueReference="1005" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="support[4].x" valueReference="1006" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="support[4].uplift" valueReference="1007" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="support[5].x" valueReference="1008" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="support[5].uplift" valueReference="1009" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="support[6].x" valueReference="1010" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="support[6].uplift" valueReference="1011" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="support[7].x" valueReference="1012" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="support[7].uplift" valueReference="1013" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="support[8].x" valueReference="1014" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="support[8].uplift" valueReference="1015" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="support[9].x" valueReference="1016" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="support[9].uplift" valueReference="1017" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="support[10].x" valueReference="1018" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="support[10].uplift" valueReference="1019" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="support[11].x" valueReference="1020" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="support[11].uplift" valueReference="1021" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="support[12].x" valueReference="1022" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="support[12].uplift" valueReference="1023" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="support[13].x" valueReference="1024" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="support[13].uplift" valueReference="1025" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="support[14].x" valueReference="1026" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="support[14].uplift" valueReference="1027" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="support[15].x" valueReference="1028" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="support[15].uplift" valueReference="1029" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="support[16].x" valueReference="1030" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="support[16].uplift" valueReference="1031" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="support[17].x" valueReference="1032" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="support[17].uplift" valueReference="1033" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="support[18].x" valueReference="1034" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="support[18].uplift" valueReference="1035" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="support[19].x" valueReference="1036" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="support[19].uplift" valueReference="1037" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="support[20].x" valueReference="1038" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="support[20].uplift" valueReference="1039" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="support[21].x" valueReference="1040" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="support[21].uplift" valueReference="1041" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="support[22].x" valueReference="1042" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="support[22].uplift" valueReference="1043" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="support[23].x" valueReference="1044" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="support[23].uplift" valueReference="1045" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="support[24].x" valueReference="1046" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="support[24].uplift" valueReference="1047" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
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
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
