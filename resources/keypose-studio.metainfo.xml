<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo (https://www.freedesktop.org/software/appstream/docs/): what software
     centres show. Installed into share/metainfo; tests/resources checks it with appstreamcli. -->
<component type="desktop-application">
  <id>org.keyposestudio.KeyposeStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Keypose Studio</name>
  <name xml:lang="ja">キーポーズ・スタジオ</name>
  <summary>Find and review the key poses of a dance</summary>
  <summary xml:lang="ja">舞踊のキーポーズを検出・確認する</summary>
  <description>
    <p>
      Keypose Studio finds the key poses of a dance, the moments when the whole body nearly stops
      on a beat, from its music and its motion capture (C3D, BVH or ASF/AMC). It splits the dance
      into the motion primitives between them and lets a dance master accept, move or reject
      each key pose while watching a 3D skeleton and listening to the music.
    </p>
    <p xml:lang="ja">
      音楽とモーションキャプチャ (C3D、BVH、ASF/AMC) から、舞踊のキーポーズ (拍の上で全身がほぼ止まる瞬間、とめ) を検出します。
      師匠は 3D の骨格を見て音楽を聴きながら、キーポーズを一つずつ承認・移動・却下できます。
    </p>
    <p>
      The review is exported as CSV, JSON, Audacity labels, ELAN annotations, C3D events, motion
      clips per primitive and a printable PDF sheet.
    </p>
  </description>
  <launchable type="desktop-id">keypose-studio.desktop</launchable>
  <categories>
    <category>Education</category>
    <category>Art</category>
  </categories>
  <keywords>
    <keyword>dance</keyword>
    <keyword>motion capture</keyword>
    <keyword>key pose</keyword>
    <keyword>beat</keyword>
  </keywords>
  <provides>
    <binary>keypose</binary>
    <binary>keypose-studio</binary>
    <mediatype>application/x-keypose-session</mediatype>
    <mediatype>application/x-c3d</mediatype>
    <mediatype>application/x-bvh</mediatype>
    <mediatype>text/x-acclaim-asf</mediatype>
    <mediatype>text/x-acclaim-amc</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17"/>
  </releases>
</component>
