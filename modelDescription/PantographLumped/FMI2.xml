<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PantographLumped"
  guid="{f822dfc0-d839-8bc8-151b-7bd3fb3072cd}"
  description="EN 50318 reference pantograph: three lumped masses, exact integration for a held contact force"
  generationTool="contactline fmi-export 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="PantographLumped"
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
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
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="contact_force" valueReference="1" description="force from the wire on the collector head, positive pushing it down" causality="input" variability="continuous">
      <Real unit="N" start="169"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="head_position" valueReference="2" description="collector head displacement from its initial static position, up positive" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="head_velocity" valueReference="3" description="time derivative of head_position" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="m1_position" valueReference="4" description="lower frame mass m1 displacement from its static position, up positive" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="m2_position" valueReference="5" description="upper frame mass m2 displacement from its static position, up positive" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="m3_position" valueReference="6" description="head mass m3 displacement from its static position, up positive" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="m1" valueReference="10" description="lower frame mass (EN 50318 reference: 6 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" start="6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="m2" valueReference="11" description="upper frame mass (EN 50318 reference: 9 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" start="9"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="m3" valueReference="12" description="collector head mass (EN 50318 reference: 7.5 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" start="7.5"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="k1" valueReference="13" description="roof to m1 stiffness (EN 50318 reference: 160 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="160"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="k2" valueReference="14" description="m1 to m2 stiffness (EN 50318 reference: 15500 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="15500"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="k3" valueReference="15" description="m2 to head stiffness (EN 50318 reference: 7000 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="7000"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="c1" valueReference="16" description="roof to m1 damping (unknown in the sources; 100 is the recalled benchmark value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="100"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="c2" valueReference="17" description="m1 to m2 damping (unknown in the sources; 0 is the recalled benchmark value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="c3" valueReference="18" description="m2 to head damping (unknown in the sources; 0 is the recalled benchmark value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="static_force" valueReference="20" description="static uplift F0 on m1 (unknown in the sources; 169 N gives the 320 km/h target mean)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="169"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="aero_coefficient" valueReference="21" description="aerodynamic uplift coefficient c_a in F0 + c_a v^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="speed" valueReference="22" description="train speed v for the aerodynamic uplift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0" start="88.88888888888889"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="static_contact_force" valueReference="23" description="F0 + c_a v^2: the contact force that holds the pantograph at its initial position" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
