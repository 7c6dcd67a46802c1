<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.houghfusion.HoughFusion</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>HoughFusion</name>
  <summary>Teach a robot a new object from RGB-D video</summary>
  <description>
    <p>
      HoughFusion turns a short RGB-D video into training data and a detector. It fuses
      the video into a KinectFusion model, lets you place a 3D box around the object once,
      and writes every frame's colour, depth, object mask and object pose. It then grows a
      Hough forest on the GPU in seconds and detects the object live, with its class and
      orientation.
    </p>
    <ul>
      <li>Live KinectFusion tracking and a free-viewpoint model view</li>
      <li>Box placement with one click, gizmos, and undo for every edit</li>
      <li>Hough-forest training on the GPU or the CPU, with identical trees</li>
      <li>Live detection with a view of the Hough voting space</li>
      <li>A command line, hf, that runs every stage headless</li>
    </ul>
  </description>
  <launchable type="desktop-id">houghfusion.desktop</launchable>
  <provides>
    <binary>houghfusion</binary>
    <binary>hf</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>ImageProcessing</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-25"/>
  </releases>
</component>
