<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.tensorcal.TensorCal</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>TensorCal</name>
  <summary>Calibrate cross-shaped magnetic gradient tensor arrays</summary>
  <description>
    <p>
      TensorCal calibrates arrays of four three-axis fluxgate magnetometers on a cross:
      it records the array while it is turned through a guided set of orientations,
      estimates each sensor's scale, non-orthogonality, misalignment and offset errors
      from the invariants of the measured gradient tensor (the DA-LM method and
      closed-form and scalar alternatives), and exports a calibration file, corrected
      data and a PDF report.
    </p>
    <p>Features:</p>
    <ul>
      <li>Live acquisition from a serial device speaking the $TCS line protocol</li>
      <li>Guided rotation procedure with attitude coverage</li>
      <li>Calibration with parameter uncertainties and an identifiability verdict</li>
      <li>Magnetic target localisation before and after calibration</li>
      <li>A command-line tool and a simulated instrument for tests and demonstrations</li>
    </ul>
  </description>
  <launchable type="desktop-id">tensorcal.desktop</launchable>
  <developer_name>The TensorCal team</developer_name>
  <categories>
    <category>Science</category>
    <category>Physics</category>
  </categories>
  <provides>
    <binary>tensorcal</binary>
    <binary>tensorcal-cli</binary>
    <binary>tensorcal-sim</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.2.0" date="2026-12-24">
      <description>
        <p>Temperature terms and the outcome in every export, a manual in the program and man pages, stricter import and output checks, and a more robust outlier test.</p>
      </description>
    </release>
    <release version="0.1.0" date="2026-12-17">
      <description>
        <p>First release: acquisition, calibration, export, positioning and packages.</p>
      </description>
    </release>
  </releases>
</component>
