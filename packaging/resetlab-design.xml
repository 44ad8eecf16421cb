<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-resetlab-design">
    <comment>ResetLab design</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-json"/>
    <glob pattern="*.resetlab.json" weight="60"/>
  </mime-type>
</mime-info>
