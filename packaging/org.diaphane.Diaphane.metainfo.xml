<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata of the desktop application; checked by appstreamcli validate. -->
<component type="desktop-application">
  <id>org.diaphane.Diaphane</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Diaphane</name>
  <summary>Volume renderer with light scattering for CT, MR and colour volumes</summary>
  <description>
    <p>
      Diaphane renders CT and MR DICOM series and colour cryosection volumes with physically
      motivated light scattering. Each material's scattering is precomputed as a scatterer
      template and applied while ray casting, so translucent tissue glows where light passes
      through it, at close to the cost of plain ray casting.
    </p>
    <ul>
      <li>Opens DICOM folders, colour slice stacks, NRRD, MetaImage and NIfTI files</li>
      <li>Transfer-function and material editor with live template updates</li>
      <li>Unlit, Phong, shadowed, template-scattering and path-traced rendering</li>
      <li>Crop box and clipping plane</li>
      <li>A command line tool, diaphane-cli, for headless rendering</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.diaphane.Diaphane.desktop</launchable>
  <developer_name>Diaphane developers</developer_name>
  <categories>
    <category>Graphics</category>
    <category>MedicalSoftware</category>
    <category>Science</category>
  </categories>
  <keywords>
    <keyword>volume rendering</keyword>
    <keyword>DICOM</keyword>
    <keyword>CT</keyword>
    <keyword>MRI</keyword>
    <keyword>scattering</keyword>
  </keywords>
  <provides>
    <binary>diaphane</binary>
    <binary>diaphane-cli</binary>
    <mediatype>application/x-diaphane-project</mediatype>
  </provides>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>First release: the desktop application and the command line tool.</p>
      </description>
    </release>
  </releases>
</component>
