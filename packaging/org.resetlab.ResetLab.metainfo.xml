<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: CC0-1.0 -->
<component type="desktop-application">
  <id>org.resetlab.ResetLab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>

  <name>ResetLab</name>
  <summary>Design and tune reset controllers for precision motion</summary>

  <description>
    <p>
      ResetLab is a workbench for designing and tuning reset controllers. It places a Reset PID,
      in which a constant-in-gain, lead-in-phase reset element takes over the phase lead of the
      differentiator, side by side with a classical PID on a precision positioning stage, and
      tunes both to the same crossover frequency and phase margin.
    </p>
    <p>
      Open-loop, sensitivity and complementary sensitivity responses are shown as Bode plots
      built from the sinusoidal-input describing function, including higher-order harmonics.
      Loop metrics such as bandwidth, peak sensitivity, gain margin and low- and high-frequency
      gains are computed for every controller, together with a stability check of the reset
      system.
    </p>
    <p>
      A sampled time-domain simulation runs tracking and measurement-noise scenarios, and a
      closed-loop identification compares the simulated frequency response with the describing
      function. Every result can be exported as CSV, and complete reports can be written to PDF
      or PNG from the command line without a display.
    </p>
  </description>

  <launchable type="desktop-id">org.resetlab.ResetLab.desktop</launchable>

  <url type="homepage">https://resetlab.example.org</url>

  <developer_name>ResetLab developers</developer_name>

  <categories>
    <category>Science</category>
    <category>Engineering</category>
    <category>Education</category>
  </categories>

  <keywords>
    <keyword>control</keyword>
    <keyword>reset control</keyword>
    <keyword>PID</keyword>
    <keyword>Bode</keyword>
    <keyword>describing function</keyword>
    <keyword>loop shaping</keyword>
  </keywords>

  <provides>
    <binary>resetlab</binary>
    <mediatype>application/x-resetlab-design</mediatype>
  </provides>

  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>

  <content_rating type="oars-1.1"/>

  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>
          First release: Reset PID and PID tuning, describing-function Bode plots, sensitivity
          analysis, time-domain simulation and headless PDF and PNG reports.
        </p>
      </description>
    </release>
  </releases>
</component>
