format: pipetool/scene-1
name: room_0087
cell: 0.1
room: [7.3, 5.5, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 2.8]
- kind: column
  min: [0.0, 5.1, 0.0]
  max: [0.4, 5.5, 2.8]
- kind: column
  min: [6.9, 0.0, 0.0]
  max: [7.3, 0.4, 2.8]
- kind: column
  min: [6.9, 5.1, 0.0]
  max: [7.3, 5.5, 2.8]
- kind: column
  min: [3.6, 0.0, 0.0]
  max: [4.0, 0.4, 2.8]
- kind: column
  min: [3.6, 5.1, 0.0]
  max: [4.0, 5.5, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.1]
  max: [7.3, 0.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 5.1, 2.1]
  max: [7.3, 5.5, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.1]
  max: [0.4, 5.5, 2.8]
  role: main
- kind: beam
  min: [6.9, 0.0, 2.1]
  max: [7.3, 5.5, 2.8]
  role: main
- kind: beam
  min: [3.6, 0.0, 2.1]
  max: [4.0, 5.5, 2.8]
  role: main
- kind: beam
  min: [2.0, 0.0, 2.4]
  max: [2.3, 5.5, 2.8]
  role: secondary
- kind: beam
  min: [4.2, 0.0, 2.4]
  max: [4.5, 5.5, 2.8]
  role: secondary
pipes:
- id: p1
  start: [1.85, 5.5, 1.75]
  end: [3.45, 0.0, 1.35]
  diameter: 0.1
