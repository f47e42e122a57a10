// Stage 0 selects a green texture factor; the pass leaves everything else to the device.
technique T { pass P { TextureFactor = 0xff00ff00; ColorArg1[0] = TFactor; AlphaArg1[0] = TFactor; } }
