format: pipetool/scene-1
name: room_0073
cell: 0.1
room: [7.5, 9.8, 2.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 2.9]
- kind: column
  min: [0.0, 9.1, 0.0]
  max: [0.7, 9.8, 2.9]
- kind: column
  min: [0.0, 4.7, 0.0]
  max: [0.7, 5.4, 2.9]
- kind: column
  min: [6.8, 0.0, 0.0]
  max: [7.5, 0.7, 2.9]
- kind: column
  min: [6.8, 9.1, 0.0]
  max: [7.5, 9.8, 2.9]
- kind: column
  min: [6.8, 4.7, 0.0]
  max: [7.5, 5.4, 2.9]
- kind: column
  min: [3.3, 0.0, 0.0]
  max: [4.0, 0.7, 2.9]
- kind: column
  min: [3.3, 9.1, 0.0]
  max: [4.0, 9.8, 2.9]
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [7.5, 0.4, 2.9]
  role: main
- kind: beam
  min: [0.0, 9.4, 2.2]
  max: [7.5, 9.8, 2.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [0.4, 9.8, 2.9]
  role: main
- kind: beam
  min: [7.1, 0.0, 2.2]
  max: [7.5, 9.8, 2.9]
  role: main
- kind: beam
  min: [3.4, 0.0, 2.2]
  max: [3.8, 9.8, 2.9]
  role: main
- kind: beam
  min: [0.0, 4.8, 2.2]
  max: [7.5, 5.2, 2.9]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.6]
  max: [7.5, 3.6, 2.9]
  role: secondary
- kind: beam
  min: [0.0, 6.4, 2.6]
  max: [7.5, 6.6, 2.9]
  role: secondary
- kind: beam
  min: [0.0, 8.5, 2.6]
  max: [7.5, 8.7, 2.9]
  role: secondary
pipes:
- id: p1
  start: [3.25, 0.0, 1.25]
  end: [5.15, 9.8, 1.35]
  diameter: 0.1
