<world>
    <window width="640" height="480"/>
    <camera>
        <position x="5" y="5" z="5"/>
        <lookAt x="0" y="0" z="0"/>
        <up x="0" y="1" z="0"/>
        <projection fov="45" near="0.5" far="200"/>
    </camera>
    <lights>
        <light type="point" posx="0" posy="10" posz="0" constant="1" linear="0.1" quadratic="0.01">
            <diffuse R="255" G="200" B="150"/>
            <specular R="255" G="255" B="255"/>
            <ambient R="10" G="10" B="10"/>
        </light>
        <light type="directional" dirx="1" diry="1" dirz="1"/>
        <light type="spotlight" posX="0" posY="2" posZ="4" dirX="0" dirY="-2" dirZ="-4" cutoff="20" outerCutoff="30"/>
    </lights>
    <group>
        <models>
            <model file="box.3d">
                <texture file="texture.png"/>
                <color>
                    <diffuse R="200" G="100" B="50"/>
                    <ambient R="50" G="25" B="12"/>
                    <specular R="255" G="255" B="255"/>
                    <emissive R="0" G="0" B="0"/>
                    <shininess value="64"/>
                </color>
            </model>
            <model file="sub/../box.3d"/>
        </models>
    </group>
</world>
