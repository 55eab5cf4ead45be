<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Catenary"
  guid="{997d03b7-768b-799e-de50-11085f5bfd43}"
  description="ANCF catenary (fully nonlinear, or linearised about its static equilibrium) with moving penalty contact for up to 4 pantographs"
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
    <ScalarVariable name="speed" valueReference="1" description="train speed, &gt; 0 and below the contact-wire wave speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="2.2250738585072014e-308" start="88.88888888888889"/>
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
      <Real unit="s" min="1e-6" max="0.002" start="0.0005"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="support_count" valueReference="10" description="number of supports of the line (support[j] outputs beyond it are 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="model" valueReference="11" description="catenary model: nonlinear (default: the full ANCF model, Newton every step, the reference), linearised (constant matrices about the static equilibrium, contacts and slack droppers as local corrections) or split (the nonlinear model through the linearised matrices: the nonlinear remainder as a predictor and one corrector a step, the contact-wire elements at a collector and the nearby steady arms exact); their accuracy against nonlinear is in the readme" causality="parameter" variability="fixed" initial="exact">
      <String start="nonlinear"/>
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
    <!-- index 90 -->
    <ScalarVariable name="support[25].x" valueReference="1048" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="support[25].uplift" valueReference="1049" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="support[26].x" valueReference="1050" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="support[26].uplift" valueReference="1051" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="support[27].x" valueReference="1052" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="support[27].uplift" valueReference="1053" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="support[28].x" valueReference="1054" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="support[28].uplift" valueReference="1055" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="support[29].x" valueReference="1056" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="support[29].uplift" valueReference="1057" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="support[30].x" valueReference="1058" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="support[30].uplift" valueReference="1059" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="support[31].x" valueReference="1060" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="support[31].uplift" valueReference="1061" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="support[32].x" valueReference="1062" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="support[32].uplift" valueReference="1063" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="support[33].x" valueReference="1064" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="support[33].uplift" valueReference="1065" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="support[34].x" valueReference="1066" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="support[34].uplift" valueReference="1067" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="support[35].x" valueReference="1068" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="support[35].uplift" valueReference="1069" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="support[36].x" valueReference="1070" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="support[36].uplift" valueReference="1071" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="support[37].x" valueReference="1072" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="support[37].uplift" valueReference="1073" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="support[38].x" valueReference="1074" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="support[38].uplift" valueReference="1075" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="support[39].x" valueReference="1076" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="support[39].uplift" valueReference="1077" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="support[40].x" valueReference="1078" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="support[40].uplift" valueReference="1079" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="support[41].x" valueReference="1080" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="support[41].uplift" valueReference="1081" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="support[42].x" valueReference="1082" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="support[42].uplift" valueReference="1083" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="support[43].x" valueReference="1084" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="support[43].uplift" valueReference="1085" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="support[44].x" valueReference="1086" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="support[44].uplift" valueReference="1087" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="support[45].x" valueReference="1088" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="support[45].uplift" valueReference="1089" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="support[46].x" valueReference="1090" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="support[46].uplift" valueReference="1091" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="support[47].x" valueReference="1092" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="support[47].uplift" valueReference="1093" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="support[48].x" valueReference="1094" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="support[48].uplift" valueReference="1095" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="support[49].x" valueReference="1096" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="support[49].uplift" valueReference="1097" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="support[50].x" valueReference="1098" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="support[50].uplift" valueReference="1099" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="support[51].x" valueReference="1100" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="support[51].uplift" valueReference="1101" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="support[52].x" valueReference="1102" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="support[52].uplift" valueReference="1103" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="support[53].x" valueReference="1104" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="support[53].uplift" valueReference="1105" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="support[54].x" valueReference="1106" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="support[54].uplift" valueReference="1107" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="support[55].x" valueReference="1108" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="support[55].uplift" valueReference="1109" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="support[56].x" valueReference="1110" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="support[56].uplift" valueReference="1111" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="support[57].x" valueReference="1112" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="support[57].uplift" valueReference="1113" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="support[58].x" valueReference="1114" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="support[58].uplift" valueReference="1115" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="support[59].x" valueReference="1116" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="support[59].uplift" valueReference="1117" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="support[60].x" valueReference="1118" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="support[60].uplift" valueReference="1119" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="support[61].x" valueReference="1120" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="support[61].uplift" valueReference="1121" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="support[62].x" valueReference="1122" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="support[62].uplift" valueReference="1123" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="support[63].x" valueReference="1124" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="support[63].uplift" valueReference="1125" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="support[64].x" valueReference="1126" description="x of the support (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="support[64].uplift" valueReference="1127" description="contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)" causality="output" variability="continuous" initial="calculated">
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
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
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
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
