models/players/x/skin
{
	cull none
	{
		map models/players/x/skin.tga
		rgbGen lightingDiffuse
	}
	{
		map $lightmap
		blendFunc GL_DST_COLOR GL_ZERO
		tcMod scroll 0.5 -1
	}
}
